//! Stop requests from outside: SIGINT (Ctrl-C) and SIGTERM (`kill`, and Slurm's `scancel`
//! and time limit, which send SIGTERM some seconds before SIGKILL).
//!
//! Owns one process-wide flag. [`install`] points both signals at it; a running job reads
//! it after every engine step ([`crate::execute::job`]), writes its checkpoint and stops,
//! and the runner starts no new job, so an interrupted sweep loses no simulated time. A
//! second signal ends the process at once (exit status 130), for a user who will not wait
//! for the checkpoints. Without [`install`] (the library's tests, other callers) the flag
//! never rises and signals keep their default action.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

/// Exit status of the second signal (128 + SIGINT, the shell's convention for Ctrl-C).
const FORCED_EXIT: i32 = 130;

fn flag() -> &'static Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
}

/// Routes SIGINT and SIGTERM to the stop flag (idempotent).
pub fn install() -> std::io::Result<()> {
    static DONE: OnceLock<()> = OnceLock::new();
    if DONE.get().is_some() {
        return Ok(());
    }
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // Registered first, so it sees the flag as the previous signal left it.
        signal_hook::flag::register_conditional_shutdown(sig, FORCED_EXIT, Arc::clone(flag()))?;
        signal_hook::flag::register(sig, Arc::clone(flag()))?;
    }
    let _ = DONE.set(());
    Ok(())
}

/// True once a stop signal has arrived.
#[inline]
pub fn requested() -> bool {
    flag().load(Ordering::Relaxed)
}
