//! SIGINT and SIGTERM (Ctrl-C, Slurm's time limit) raise a flag that the
//! run loop checks, so a run stops at the next chunk of steps with its
//! checkpoint written; a second SIGINT ends the process at once.

use crate::exit::CliError;
use signal_hook::consts::{SIGINT, SIGTERM};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// The signals a run listens to, and which one arrived.
pub struct Signals {
    stop: Arc<AtomicBool>,
    which: Arc<AtomicUsize>,
}

impl Signals {
    /// Registers the handlers.
    pub fn install() -> Result<Self, CliError> {
        let stop = Arc::new(AtomicBool::new(false));
        let which = Arc::new(AtomicUsize::new(0));
        let failed = |e: std::io::Error| CliError::failure(format!("cannot handle signals: {e}"));
        signal_hook::flag::register_conditional_shutdown(SIGINT, 130, Arc::clone(&stop))
            .map_err(failed)?;
        for sig in [SIGINT, SIGTERM] {
            signal_hook::flag::register(sig, Arc::clone(&stop)).map_err(failed)?;
            signal_hook::flag::register_usize(sig, Arc::clone(&which), sig as usize)
                .map_err(failed)?;
        }
        Ok(Self { stop, which })
    }

    /// Raised once a signal arrived.
    pub fn flag(&self) -> &AtomicBool {
        &self.stop
    }

    fn signal(&self) -> usize {
        self.which.load(Ordering::Relaxed)
    }

    /// `SIGINT` or `SIGTERM`.
    pub fn name(&self) -> &'static str {
        if self.signal() == SIGTERM as usize {
            "SIGTERM"
        } else {
            "SIGINT"
        }
    }

    /// 128 + the signal's number, as a shell reports a process it ended.
    pub fn exit_code(&self) -> u8 {
        128 + self.signal().min(127) as u8
    }
}
