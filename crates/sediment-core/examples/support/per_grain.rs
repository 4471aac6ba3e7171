//! Events per grain, for the sleeping diagnostics (`awake`, `churn`): a pair event counts
//! for both grains, a plate or surface contact for its grain.
use sediment_core::{EventHandler, PhysicalEvent, Simulation};
use std::ops::ControlFlow;

/// Events per grain since the caller last reset the counts.
pub struct PerGrain(pub Vec<u64>);

impl EventHandler for PerGrain {
    fn before_event(
        &mut self,
        _: &Simulation,
        _: f64,
        e: Option<PhysicalEvent>,
    ) -> ControlFlow<()> {
        match e {
            Some(PhysicalEvent::Pair(a, b)) => {
                self.0[a] += 1;
                self.0[b] += 1;
            }
            Some(PhysicalEvent::Plate(a)) | Some(PhysicalEvent::Surface(a)) => self.0[a] += 1,
            None => {}
        }
        ControlFlow::Continue(())
    }
}
