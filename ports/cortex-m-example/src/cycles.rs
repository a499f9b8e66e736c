//! Cycles from SysTick.
//!
//! SysTick runs from the core clock and counts down 24 bits, so one step
//! is timed at a time (a step must take fewer than 2^24 cycles: 0.26 s at
//! 64 MHz) and the ticks are summed.
//!
//! On silicon one tick is one core cycle. Under QEMU it is not: with
//! `-icount shift=0` QEMU executes one instruction per nanosecond of
//! virtual time while SysTick ticks at the board's nominal clock (25 MHz on
//! mps2-an386, so 40 instructions per tick). [`Clock::start`] therefore
//! times a loop of known length and [`Clock::cycles`] scales ticks by the
//! instructions per tick it found: under QEMU the printed "cycles" are
//! instructions executed (QEMU's cycles, one per instruction), a lower
//! bound of a real core's cycles, which also pay for loads, taken branches,
//! divisions and flash wait states. The calibration is the default
//! feature `qemu`; on a board build with `--no-default-features` and the
//! printed cycles are SysTick's own.

use cortex_m::peripheral::{SYST, syst::SystClkSource};

/// SysTick's reload span.
const WRAP: u32 = 1 << 24;

/// The started SysTick and its cycles per tick.
pub struct Clock {
    /// Cycles (on QEMU: instructions) per SysTick tick.
    per_tick: f64,
}

impl Clock {
    /// Starts SysTick on the core clock, free running, and calibrates it.
    pub fn start() -> Self {
        let mut syst = cortex_m::Peripherals::take().map(|p| p.SYST);
        if let Some(s) = syst.as_mut() {
            s.set_clock_source(SystClkSource::Core);
            s.set_reload(WRAP - 1);
            s.clear_current();
            s.enable_counter();
        }
        let mut clock = Self { per_tick: 1.0 };
        if cfg!(feature = "qemu") {
            clock.per_tick = clock.instructions_per_tick();
        }
        clock
    }

    /// The current count (counts down).
    pub fn now(&self) -> u32 {
        SYST::get_current()
    }

    /// Ticks since `start` (a count from [`Clock::now`]), fewer than 2^24.
    pub fn since(&self, start: u32) -> u64 {
        u64::from(start.wrapping_sub(SYST::get_current()) % WRAP)
    }

    /// `ticks` in cycles.
    pub fn cycles(&self, ticks: u64) -> f64 {
        ticks as f64 * self.per_tick
    }

    /// Instructions per tick: two loops of `subs; bne` whose lengths differ
    /// by a million iterations (their difference cancels the call).
    fn instructions_per_tick(&self) -> f64 {
        let (short, long) = (100_000u32, 1_100_000u32);
        let t = self.now();
        spin(short);
        let a = self.since(t);
        let t = self.now();
        spin(long);
        let b = self.since(t);
        2.0 * f64::from(long - short) / (b.saturating_sub(a).max(1)) as f64
    }
}

/// Executes `n` times the two instructions `subs; bne`.
#[inline(never)]
fn spin(n: u32) {
    // SAFETY: a register-only countdown loop: no memory, no stack.
    unsafe {
        core::arch::asm!(
            "2:",
            "subs {0}, #1",
            "bne 2b",
            inout(reg) n => _,
            options(nomem, nostack),
        );
    }
}
