//! The two time series every run can keep: q(t) and the kinetic energy per grain. Each is
//! its own record ([`FluxSeries`], [`EnergySeries`]) and observes by appending to itself.
//! Owns nothing else.

use super::observer::{Observer, RunEnd, Sample};
use crate::output::{EnergySeries, FluxSeries};
use crate::physics::flight::vertical_at;
use crate::scenario::Scenario;

impl Observer for FluxSeries {
    type Record = FluxSeries;

    fn init(s: &Scenario) -> Option<Self> {
        s.observe.flux.then(FluxSeries::default)
    }

    /// q = Σ u / L.
    fn on_sample(&mut self, s: &Sample<'_>) {
        self.t.push(s.t);
        self.q.push(s.u.iter().sum::<f64>() / s.geometry.width);
    }

    fn finish(&self, _: &RunEnd<'_>) -> FluxSeries {
        self.clone()
    }
}

impl Observer for EnergySeries {
    type Record = EnergySeries;

    fn init(s: &Scenario) -> Option<Self> {
        s.observe.energy.then(EnergySeries::default)
    }

    fn on_sample(&mut self, s: &Sample<'_>) {
        let n = s.grains.len().max(1) as f64;
        let (mut kx, mut ky) = (0.0, 0.0);
        for g in &s.grains.grains {
            let (_, vy) = vertical_at(g, s.t, s.geometry.gravity);
            kx += 0.5 * g.vx * g.vx;
            ky += 0.5 * vy * vy;
        }
        self.t.push(s.t);
        self.kx.push(kx / n);
        self.ky.push(ky / n);
    }

    fn finish(&self, _: &RunEnd<'_>) -> EnergySeries {
        self.clone()
    }
}
