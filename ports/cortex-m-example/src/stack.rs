//! Stack peak by painting: the free RAM between the statics and the stack
//! pointer is filled with a pattern at start; the lowest word that no
//! longer holds it marks the deepest the stack has been.

/// Pattern painted over the free stack.
const PAINT: u32 = 0x5717_1e55;
/// Bytes left unpainted below the stack pointer of [`paint`]'s caller.
const MARGIN: usize = 256;

unsafe extern "C" {
    /// Initial stack pointer: the top of RAM (cortex-m-rt's `link.x`).
    static _stack_start: u32;
}

/// The free RAM between the statics (cortex-m-rt's heap start) and
/// [`MARGIN`] bytes below the current stack pointer, 4-byte aligned.
fn free() -> (usize, usize) {
    let low = cortex_m_rt::heap_start() as usize;
    let high = (cortex_m::register::msp::read() as usize).saturating_sub(MARGIN) & !3;
    (low.next_multiple_of(4), high)
}

/// Fills the free stack with [`PAINT`]. Call it first thing in `main`.
pub fn paint() {
    let (low, high) = free();
    for a in (low..high).step_by(4) {
        // SAFETY: `a` is aligned and lies between the end of the statics
        // and MARGIN bytes below this frame: RAM no live object uses.
        unsafe { core::ptr::write_volatile(a as *mut u32, PAINT) };
    }
}

/// Bytes of stack used since [`paint`]: from the top of RAM down to the
/// lowest word no longer painted (call it from the frame that painted).
pub fn peak() -> usize {
    let (low, high) = free();
    let lowest = (low..high)
        .step_by(4)
        // SAFETY: as in `paint`; only reads.
        .find(|&a| unsafe { core::ptr::read_volatile(a as *const u32) } != PAINT)
        .unwrap_or(high);
    ((&raw const _stack_start) as usize).saturating_sub(lowest)
}
