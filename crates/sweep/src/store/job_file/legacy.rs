//! The one reader of job files written before the flux splits had a group each (engine
//! 0.1 up to 2026-12-24): their `regimes` group held the contact-free flights' split under
//! plain names, the hop split under `hop_*` names and the PDF split as three scalars.
//! Such files validate against [`LEGACY_JOB_FILE`] and read into today's
//! [`RegimeSeries`], so a sweep in flight keeps its finished jobs across the upgrade.
//!
//! What the old layout did not keep reads as absent: flight counts of the contact-free
//! flights are 0, the PDF split has no per-run errors (it never had), and the hop split's
//! creeping fraction is the sum of its old in-bed and low-hop fractions.

use crate::store::schema::{self, job as s, opt, req, GroupSchema, Kind::*, Object};
use crate::store::{get_f64, get_f64s, get_str, get_u64};
use hdf5::{File, Group};
use sediment_core::{FluxSplit, RegimeSeries};
use std::sync::OnceLock;

/// The old `regimes` group.
const OLD_REGIMES: GroupSchema = GroupSchema {
    path: "regimes",
    datasets: &[
        req("t", F64s),
        req("q_creep", F64s),
        req("q_saltation", F64s),
        req("frac_rest", F64s),
        req("frac_creep", F64s),
        req("frac_saltation", F64s),
        req("bed_surface", F64s),
        req("top_hits", F64s),
        opt("hop_q_creep", F64s),
        opt("hop_q_saltation", F64s),
        opt("hop_frac_bed", F64s),
        opt("hop_frac_low", F64s),
        opt("hop_frac_saltation", F64s),
        opt("hop_density_rest", F64s),
        opt("hop_density_creep", F64s),
        opt("hop_density_saltation", F64s),
    ],
    attrs: &[
        req("q_creep_sat", F64),
        req("q_saltation_sat", F64),
        req("q_creep_sat_stderr", F64),
        req("q_saltation_sat_stderr", F64),
        req("pdf_min_velocity", F64),
        req("q_pdf_fast_sat", F64),
        req("top_hits_per_t0", F64),
        req("criterion", Str),
        opt("hop_q_creep_sat", F64),
        opt("hop_q_creep_sat_stderr", F64),
        opt("hop_q_saltation_sat", F64),
        opt("hop_q_saltation_sat_stderr", F64),
        opt("hops_low", U64),
        opt("hops_saltation", U64),
        opt("hop_criterion", Str),
        opt("saltating_share_sat", F64),
        opt("pdf_fast_share_sat", F64),
        opt("lead_criterion", Str),
        opt("hop_saltating_share_sat", F64),
    ],
};

/// A job file's layout before the splits had groups: today's, with the old `regimes`
/// group in place of the new one and its splits, and no `grain_stress`.
pub(crate) fn legacy_job_file() -> &'static [GroupSchema] {
    static LAYOUT: OnceLock<Vec<GroupSchema>> = OnceLock::new();
    LAYOUT.get_or_init(|| {
        schema::JOB_FILE
            .iter()
            .filter(|g| g.top() != s::REGIMES.path && g.path != s::GRAIN_STRESS.path)
            .copied()
            .chain([OLD_REGIMES])
            .collect()
    })
}

/// Whether `file` has the old `regimes` group.
pub(crate) fn is_legacy(file: &File) -> bool {
    file.group(s::REGIMES.path)
        .is_ok_and(|g| g.attr("q_pdf_fast_sat").is_ok() && g.group("hop").is_err())
}

fn name(n: &'static str) -> Object {
    let o = OLD_REGIMES
        .datasets
        .iter()
        .chain(OLD_REGIMES.attrs)
        .find(|o| o.name == n);
    *o.unwrap_or_else(|| panic!("`{n}` is not an old regimes object"))
}

fn f64_or_nan(g: &Group, n: &'static str) -> hdf5::Result<f64> {
    if g.attr(n).is_err() {
        return Ok(f64::NAN);
    }
    get_f64(g, &name(n))
}

fn f64s_or_empty(g: &Group, n: &'static str) -> hdf5::Result<Vec<f64>> {
    if g.dataset(n).is_err() {
        return Ok(Vec::new());
    }
    get_f64s(g, &name(n))
}

fn u64_or_zero(g: &Group, n: &'static str) -> hdf5::Result<u64> {
    if g.attr(n).is_err() {
        return Ok(0);
    }
    get_u64(g, &name(n))
}

fn str_or(g: &Group, n: &'static str, default: &str) -> hdf5::Result<String> {
    if g.attr(n).is_err() {
        return Ok(default.to_string());
    }
    get_str(g, &name(n))
}

/// The old `regimes` group as today's record.
pub(crate) fn read_regimes(file: &File) -> hdf5::Result<RegimeSeries> {
    let g = file.group(s::REGIMES.path)?;
    let steady = file.group(s::STEADY.path)?;
    let q_sat = get_f64(&steady, &s::STEADY_Q_SAT)?;
    let frac_rest = f64s_or_empty(&g, "frac_rest")?;
    let (bed, low) = (
        f64s_or_empty(&g, "hop_frac_bed")?,
        f64s_or_empty(&g, "hop_frac_low")?,
    );
    let free_flight = FluxSplit {
        definition: str_or(&g, "criterion", "")?,
        q_creep: f64s_or_empty(&g, "q_creep")?,
        q_saltation: f64s_or_empty(&g, "q_saltation")?,
        frac_rest: frac_rest.clone(),
        frac_creep: f64s_or_empty(&g, "frac_creep")?,
        frac_saltation: f64s_or_empty(&g, "frac_saltation")?,
        q_creep_sat: f64_or_nan(&g, "q_creep_sat")?,
        q_creep_sat_stderr: f64_or_nan(&g, "q_creep_sat_stderr")?,
        q_saltation_sat: f64_or_nan(&g, "q_saltation_sat")?,
        q_saltation_sat_stderr: f64_or_nan(&g, "q_saltation_sat_stderr")?,
        saltating_share: f64_or_nan(&g, "saltating_share_sat")?,
        ..FluxSplit::none("")
    };
    let hop = FluxSplit {
        definition: str_or(&g, "hop_criterion", "")?,
        q_creep: f64s_or_empty(&g, "hop_q_creep")?,
        q_saltation: f64s_or_empty(&g, "hop_q_saltation")?,
        frac_creep: bed.iter().zip(&low).map(|(b, l)| b + l).collect(),
        frac_rest: if bed.is_empty() {
            Vec::new()
        } else {
            frac_rest
        },
        frac_saltation: f64s_or_empty(&g, "hop_frac_saltation")?,
        q_creep_sat: f64_or_nan(&g, "hop_q_creep_sat")?,
        q_creep_sat_stderr: f64_or_nan(&g, "hop_q_creep_sat_stderr")?,
        q_saltation_sat: f64_or_nan(&g, "hop_q_saltation_sat")?,
        q_saltation_sat_stderr: f64_or_nan(&g, "hop_q_saltation_sat_stderr")?,
        saltating_share: f64_or_nan(&g, "hop_saltating_share_sat")?,
        flights_creep: u64_or_zero(&g, "hops_low")?,
        flights_saltation: u64_or_zero(&g, "hops_saltation")?,
        density_rest: f64s_or_empty(&g, "hop_density_rest")?,
        density_creep: f64s_or_empty(&g, "hop_density_creep")?,
        density_saltation: f64s_or_empty(&g, "hop_density_saltation")?,
        ..FluxSplit::none("")
    };
    let fast = f64_or_nan(&g, "q_pdf_fast_sat")?;
    let pdf = FluxSplit {
        q_creep_sat: q_sat - fast,
        q_saltation_sat: fast,
        saltating_share: f64_or_nan(&g, "pdf_fast_share_sat")?,
        split_velocity: f64_or_nan(&g, "pdf_min_velocity")?,
        ..FluxSplit::none("pdf: faster than the steady PDF's interior minimum (older job file)")
    };
    Ok(RegimeSeries {
        t: f64s_or_empty(&g, "t")?,
        bed_surface: f64s_or_empty(&g, "bed_surface")?,
        top_hits: f64s_or_empty(&g, "top_hits")?,
        top_hits_per_t0: f64_or_nan(&g, "top_hits_per_t0")?,
        lead_criterion: str_or(&g, "lead_criterion", "")?,
        hop,
        free_flight,
        pdf,
    })
}
