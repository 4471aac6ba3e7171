//! The fluid under feedback across u*: per u*, over the seeds, the fluid profile u_f(y) and
//! the stress it carries τ_f(y) beside the fixed profile, the fluid speed at the bed surface
//! and the share of the driving stress the grains carry there (the jobs' `fluid` groups,
//! [`sediment_core::observers::fluid`]).
//!
//! Owns these statistics. Mean and standard error per u* as for τ_g
//! ([`super::regimes`]): with n ≥ 2 seeds the seeds' scatter over √n, with one seed its
//! batch-means error. Empty where a job lacks the group (feedback off) or the jobs'
//! heights differ.

use super::stats;
use crate::store::{EnsembleTable, FluidTable, JobRecord};
use sediment_core::FluidFeedback;

/// The fluid table of one ensemble from its points (u* ascending, records per u*).
pub fn table(points: &[(f64, Vec<&JobRecord>)]) -> FluidTable {
    let all = || points.iter().flat_map(|(_, rs)| rs.iter());
    let Some(first) = all().next().and_then(|r| r.fluid.as_ref()) else {
        return FluidTable::default();
    };
    let y = &first.y;
    if y.is_empty() || !all().all(|r| r.fluid.as_ref().is_some_and(|f| &f.y == y)) {
        return FluidTable::default();
    }
    let fluids = |rs: &[&JobRecord]| -> Vec<FluidFeedback> {
        rs.iter()
            .map(|r| r.fluid.clone().expect("checked above"))
            .collect()
    };
    // One value of the ensemble's jobs, NaN where they differ (or it is undefined).
    let common = |get: fn(&FluidFeedback) -> f64| {
        let v = get(first);
        if all().all(|r| get(r.fluid.as_ref().expect("checked above")).to_bits() == v.to_bits()) {
            v
        } else {
            f64::NAN
        }
    };
    let mut t = FluidTable {
        y: y.clone(),
        density_ratio: common(|f| f.density_ratio),
        drag_coefficient: common(|f| f.drag_coefficient),
        response_time: common(|f| f.response_time),
        resolution: common(|f| f.resolution),
        ..FluidTable::default()
    };
    for (_, rs) in points {
        let fs = fluids(rs);
        for k in 0..y.len() {
            let (m, s) = mean_sem(&fs, |f| (f.u[k], f.u_stderr[k]));
            t.u.push(m);
            t.u_sem.push(s);
            let (m, s) = mean_sem(&fs, |f| (f.tau_f[k], f.tau_f_stderr[k]));
            t.tau_f.push(m);
            t.tau_f_sem.push(s);
            // Functions of u* alone: every seed's is the same.
            t.u_fixed.push(fs[0].u_fixed[k]);
            t.tau.push(fs[0].tau[k]);
        }
        let (m, s) = mean_sem(&fs, |f| (f.surface_height, f.surface_height_stderr));
        t.surface_height.push(m);
        t.surface_height_sem.push(s);
        let (m, s) = mean_sem(&fs, |f| (f.surface_u, f.surface_u_stderr));
        t.surface_u.push(m);
        t.surface_u_sem.push(s);
        t.surface_u_fixed
            .push(stats::mean_finite(fs.iter().map(|f| f.surface_u_fixed)));
        let (m, s) = mean_sem(&fs, |f| (f.grain_share, f.grain_share_stderr));
        t.grain_share.push(m);
        t.grain_share_sem.push(s);
    }
    t
}

/// The lines `sweep aggregate` prints for an ensemble with feedback on (empty with it
/// off): the coupling's parameters, then per u* the bed surface, the fluid speed there with
/// the fixed profile's at the same height, and the grains' share of τ there.
pub fn lines(e: &EnsembleTable) -> String {
    let f = &e.fluid;
    if !f.measured() {
        return String::new();
    }
    let mut out = format!(
        "fluid feedback ({}), at the bed surface y_s:\n",
        parameters(f)
    );
    out.push_str(&format!(
        "{:>8}  {:>8}  {:>10}  {:>10}  {:>12}  {:>10}  {:>10}\n",
        "u*", "y_s", "u_f(y_s)", "sem", "u_fixed(y_s)", "tau_g/tau", "sem"
    ));
    for i in 0..e.u_star.len() {
        out.push_str(&format!(
            "{:>8}  {:>8.3}  {:>10.4}  {:>10.2e}  {:>12.4}  {:>10.4}  {:>10.2e}\n",
            e.u_star[i],
            f.surface_height[i],
            f.surface_u[i],
            f.surface_u_sem[i],
            f.surface_u_fixed[i],
            f.grain_share[i],
            f.grain_share_sem[i]
        ));
    }
    out
}

/// The coupling's parameters in words: ρ_f/ρ_p, C_D where the drag law has one, T_f, Δy.
pub fn parameters(f: &FluidTable) -> String {
    let mut p = vec![format!("rho_f/rho_p = {}", f.density_ratio)];
    if f.drag_coefficient.is_finite() {
        p.push(format!("C_D = {:.4}", f.drag_coefficient));
    }
    p.push(format!("T_f = {} t0", f.response_time));
    p.push(format!("dy = {} l0", f.resolution));
    p.join(", ")
}

/// Mean and standard error over the seeds' finite values (one seed: its own error).
fn mean_sem(fs: &[FluidFeedback], value: impl Fn(&FluidFeedback) -> (f64, f64)) -> (f64, f64) {
    stats::over_seeds(fs.iter().map(value))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::job_file::tests::{meta, output, scratch};
    use crate::store::{read_job, write_job};

    /// A job record as read back from a job file.
    fn record() -> JobRecord {
        let p = scratch("analyze-fluid").join("j.h5");
        write_job(&p, &meta(), &output()).unwrap();
        read_job(&p).unwrap()
    }

    fn fluid(u_s: f64) -> FluidFeedback {
        FluidFeedback {
            y: vec![1.0, 2.0],
            u: vec![0.5, 2.0],
            u_stderr: vec![0.1, 0.1],
            u_fixed: vec![1.0, 3.0],
            tau: vec![4.0, 4.0],
            tau_f: vec![1.0, 4.0],
            tau_f_stderr: vec![0.2, 0.0],
            surface_u: u_s,
            surface_u_stderr: 0.05,
            grain_share: 0.75,
            grain_share_stderr: 0.01,
            density_ratio: 0.168,
            drag_coefficient: f64::NAN,
            ..FluidFeedback::default()
        }
    }

    #[test]
    fn seeds_average_and_one_seed_keeps_its_own_error() {
        let mut a = record();
        a.fluid = Some(fluid(1.0));
        let mut b = record();
        b.fluid = Some(fluid(2.0));
        let t = table(&[(1.0, vec![&a]), (2.0, vec![&a, &b])]);
        assert_eq!(t.y, vec![1.0, 2.0]);
        assert_eq!(t.surface_u, vec![1.0, 1.5]);
        assert_eq!(t.surface_u_sem[0], 0.05);
        assert!((t.surface_u_sem[1] - 0.5).abs() < 1e-15);
        assert_eq!(t.row(&t.u, 1), &[0.5, 2.0]);
        assert_eq!(t.density_ratio, 0.168);
        assert!(t.drag_coefficient.is_nan());
    }

    #[test]
    fn without_the_group_the_table_is_empty() {
        let mut a = record();
        let b = record();
        a.fluid = Some(fluid(1.0));
        assert!(!table(&[(1.0, vec![&b])]).measured());
        assert!(!table(&[(1.0, vec![&a, &b])]).measured());
    }
}
