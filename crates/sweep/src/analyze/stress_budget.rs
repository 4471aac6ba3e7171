//! The stress budget of the fixed profile: per u*, how much of the fluid's driving shear
//! stress the grains above the bed take, and so whether the source's fixed profile is
//! self-consistent.
//!
//! The fluid can hand the grains above a height y at most the stress that drives it there,
//! τ(y) = ρ_f τ̂(y), with τ̂ = u*² under the log profile (constant in height) and
//! τ̂ = ν_f u* (h − y) under the parabolic one (the laminar channel's stress, which gives the
//! parabola's slope u* (h − y)). The fixed profile ignores that bound: the grains take
//! τ_g(y), the grain-borne stress of the jobs' `grain_stress` observer, whatever it is. At
//! the bed surface y_s (the ensemble's mean steady `bed_surface_mean`) the budget gives,
//! per u*:
//!
//! - **τ_g(y_s)**, interpolated linearly between the edges `grain_stress` is measured at,
//!   with its standard error over the seeds;
//! - **the density ratio needed**, r_c = τ_g(y_s) / (ρ_p τ̂(y_s)): the fixed profile hands
//!   the grains above the bed no more than the fluid has exactly when ρ_f/ρ_p ≥ r_c. It
//!   does not depend on the ratio itself, because the fixed profile's drag does not (the
//!   quadratic law's C_D ρ_f/ρ_p is one parameter);
//! - **the share** τ_g(y_s)/τ(y_s) = r_c / r at the scenario's own ratio r (the empirical
//!   drag law's `drag.density_ratio`, given or default: one fluid density in the model);
//! - **the height where the fluid is spent**, y_f: the highest height at which τ_g(y)
//!   reaches τ(y) at ratio r (linear between the edges; NaN where τ_g stays below τ down to
//!   the plate). Below y_f the fixed profile hands the grains momentum the fluid does not
//!   have: a fluid that feeds back would not reach there.
//!
//! ρ_p is the small grain's 2-D density, unit mass over the area of a disk of diameter
//! `grains.d_small`, as fluid feedback defines it (docs/model.md, *Fluid feedback*); ν_f is
//! the drag's `drag.viscosity` (given or default).
//!
//! Owns these numbers and their rule. It reads an [`EnsembleTable`] and the scenario of one
//! of its jobs; it does not measure τ_g ([`sediment_core::grain_stress`]) or y_s
//! ([`sediment_core::surface`]), nor store anything ([`crate::store`]).

use crate::define::SweepJob;
use crate::store::summary::StressBudgetPoints;
use crate::store::EnsembleTable;
use sediment_core::{Profile, Scenario};
use std::f64::consts::PI;

/// The scenario's numbers the budget needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BudgetScene {
    /// The fluid profile.
    pub profile: Profile,
    /// Box height h (l0).
    pub height: f64,
    /// ν_f (l0²/t0), the fluid's kinematic viscosity (enters the parabolic τ̂ only).
    pub viscosity: f64,
    /// ρ_f/ρ_p, the scenario's density ratio.
    pub density_ratio: f64,
    /// ρ_p, the small grain's 2-D density (unit masses per l0²).
    pub grain_density: f64,
}

impl BudgetScene {
    /// The numbers of `s`.
    pub fn of(s: &Scenario) -> Self {
        let r = 0.5 * s.grains.d_small;
        BudgetScene {
            profile: s.fluid.profile,
            height: s.domain.height,
            viscosity: s.drag.resolved_viscosity(),
            density_ratio: s.drag.resolved_density_ratio(),
            grain_density: 1.0 / (PI * r * r),
        }
    }

    /// τ̂(y) = τ(y)/ρ_f at `u_star` (l0²/t0²).
    pub fn tau_hat(&self, u_star: f64, y: f64) -> f64 {
        match self.profile {
            Profile::Log => u_star * u_star,
            Profile::Parabolic => self.viscosity * u_star * (self.height - y).max(0.0),
        }
    }
}

/// The budget of every ensemble, in their order, each from the scenario of its first job
/// in `jobs` (the sweep's; an ensemble's jobs share the fluid and the grains, only u* and
/// the seed differ). Empty where no ensemble has one.
pub fn all(ensembles: &[EnsembleTable], jobs: &[SweepJob]) -> Vec<Option<StressBudgetPoints>> {
    let budgets: Vec<_> = ensembles
        .iter()
        .map(|e| {
            let job = jobs.iter().find(|j| j.ensemble() == e.label)?;
            points(e, &BudgetScene::of(&job.scenario))
        })
        .collect();
    if budgets.iter().all(Option::is_none) {
        return Vec::new();
    }
    budgets
}

/// The budget of ensemble `e`; `None` where it lacks τ_g or the bed surface (an observer
/// was off, or the summary was aggregated before the surface was kept).
pub fn points(e: &EnsembleTable, scene: &BudgetScene) -> Option<StressBudgetPoints> {
    let r = &e.regimes;
    let edges = &r.grain_stress_y_edges;
    let bins = edges.len().checked_sub(1).filter(|&b| b > 0)?;
    let n_u = e.u_star.len();
    if r.grain_stress_tau.len() != bins * n_u || r.bed_surface_mean.len() != n_u {
        return None;
    }
    let mut p = StressBudgetPoints {
        density_ratio: scene.density_ratio,
        ..Default::default()
    };
    for (i, (&u, &y_s)) in e.u_star.iter().zip(&r.bed_surface_mean).enumerate() {
        let row = i * bins..(i + 1) * bins;
        let tau = interpolate(edges, &r.grain_stress_tau[row.clone()], y_s);
        let sem = interpolate(edges, &r.grain_stress_tau_sem[row], y_s);
        let needed = tau / (scene.grain_density * scene.tau_hat(u, y_s));
        p.tau_g_bed.push(tau);
        p.tau_g_bed_sem.push(sem);
        p.ratio_needed.push(needed);
        p.share.push(needed / scene.density_ratio);
        p.y_spent.push(spent(
            edges,
            &r.grain_stress_tau[i * bins..(i + 1) * bins],
            |y| scene.density_ratio * scene.grain_density * scene.tau_hat(u, y),
        ));
    }
    Some(p)
}

/// The highest height at which `tau_g` (one value per bin, at its lower edge) reaches
/// `tau(y)`, linear between the edges; NaN where it never does.
fn spent(edges: &[f64], tau_g: &[f64], tau: impl Fn(f64) -> f64) -> f64 {
    let excess = |k: usize| tau_g[k] - tau(edges[k]);
    let Some(k) = (0..tau_g.len()).rev().find(|&k| excess(k) >= 0.0) else {
        return f64::NAN;
    };
    if k + 1 == tau_g.len() {
        return edges[k];
    }
    let (a, b) = (excess(k), excess(k + 1));
    edges[k] + a / (a - b) * (edges[k + 1] - edges[k])
}

/// The piecewise-linear function through (`edges[k]`, `v[k]`) at `y`: `v` has one value
/// per bin, at its lower edge; the last bin's value holds above its edge. NaN at a NaN `y`.
fn interpolate(edges: &[f64], v: &[f64], y: f64) -> f64 {
    if y.is_nan() {
        return f64::NAN;
    }
    let k = edges[..v.len()].partition_point(|&e| e <= y);
    match k {
        0 => v[0],
        k if k >= v.len() => v[v.len() - 1],
        k => {
            let (a, b) = (edges[k - 1], edges[k]);
            v[k - 1] + (y - a) / (b - a) * (v[k] - v[k - 1])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(profile: Profile) -> BudgetScene {
        BudgetScene {
            profile,
            height: 16.0,
            viscosity: 0.1,
            density_ratio: 0.2,
            grain_density: 16.0 / PI,
        }
    }

    /// An ensemble of one u* whose surface lies at y = 3 and whose τ_g falls linearly from
    /// 10 at the plate to 0 at y = 5.
    fn bed(u_star: f64) -> EnsembleTable {
        let edges: Vec<f64> = (0..=32).map(|k| 0.25 * k as f64).collect();
        let bins = edges.len() - 1;
        let mut e = EnsembleTable {
            u_star: vec![u_star],
            ..Default::default()
        };
        let r = &mut e.regimes;
        r.grain_stress_tau = edges[..bins]
            .iter()
            .map(|&y| (10.0 - 2.0 * y).max(0.0))
            .collect();
        r.grain_stress_tau_sem = vec![0.1; bins];
        r.grain_stress_y_edges = edges;
        r.bed_surface_mean = vec![3.1];
        r.bed_surface_sem = vec![0.01];
        e
    }

    #[test]
    fn tau_g_is_read_at_the_surface_and_set_against_the_fluids_stress() {
        let p = points(&bed(2.0), &scene(Profile::Log)).unwrap();
        assert!((p.tau_g_bed[0] - 3.8).abs() < 1e-12, "{}", p.tau_g_bed[0]);
        let needed = 3.8 / (16.0 / PI * 4.0);
        assert!((p.ratio_needed[0] - needed).abs() < 1e-12);
        assert!((p.share[0] - needed / 0.2).abs() < 1e-12);
        assert_eq!(p.density_ratio, 0.2);
        // τ = 0.2 (16/π) 4 = 4.074 is reached where 10 − 2y = 4.074, at y = 2.963.
        let tau = 0.2 * 16.0 / PI * 4.0;
        assert!(
            (p.y_spent[0] - (10.0 - tau) / 2.0).abs() < 1e-12,
            "{}",
            p.y_spent[0]
        );
        let calm = points(&bed(10.0), &scene(Profile::Log)).unwrap();
        assert!(calm.y_spent[0].is_nan(), "τ = 102 is never reached");
    }

    #[test]
    fn the_parabolic_budget_falls_with_the_channels_stress() {
        let p = points(&bed(0.5), &scene(Profile::Parabolic)).unwrap();
        let tau_hat = 0.1 * 0.5 * (16.0 - 3.1);
        assert!((p.ratio_needed[0] - 3.8 / (16.0 / PI * tau_hat)).abs() < 1e-12);
    }

    #[test]
    fn without_the_surface_or_tau_g_there_is_no_budget() {
        let mut e = bed(2.0);
        e.regimes.bed_surface_mean.clear();
        assert!(points(&e, &scene(Profile::Log)).is_none());
        let mut e = bed(2.0);
        e.regimes.grain_stress_y_edges.clear();
        assert!(points(&e, &scene(Profile::Log)).is_none());
        let mut e = bed(2.0);
        e.regimes.bed_surface_mean = vec![f64::NAN];
        assert!(points(&e, &scene(Profile::Log)).unwrap().share[0].is_nan());
    }
}
