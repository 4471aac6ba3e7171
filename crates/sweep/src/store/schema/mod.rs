//! The one definition of the HDF5 layout: every group, dataset and attribute of a job
//! file (`jobs/<id>.h5`) and of `summary.h5`, with what each holds.
//!
//! Writing ([`super::job_file`], [`super::summary`]), validation ([`validate`]) and reading
//! all name objects through the constants here, never through string literals, and the
//! layout tables of docs/layout.md are checked against [`JOB_FILE`], [`SUMMARY_FILE`] and
//! [`MOVIES_FILE`] by a test.
//! So a name exists once.
//!
//! To add a group (say `movie` in job files): declare its objects as constants below,
//! list them in a [`GroupSchema`], add that to [`JOB_FILE`], write them in
//! `job_file.rs` with the typed helpers of [`super`] (which check the kind), and add a row
//! per object to docs/layout.md. The round-trip tests then demand that the file holds exactly the
//! declared objects and that validation rejects a file missing any required one.
//!
//! A path segment written `<e>` or `<law>` is a placeholder: the group exists once per
//! ensemble or fitted law, and validation checks every instance present.

/// What an object holds: its element type and its rank.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Scalar f64 (attribute).
    F64,
    /// Scalar u64 (attribute).
    U64,
    /// Scalar variable-length UTF-8 string (attribute).
    Str,
    /// 1-D f64 (attribute or dataset).
    F64s,
    /// 1-D u64 (dataset).
    U64s,
    /// 1-D strings (attribute or dataset).
    Strs,
    /// 2-D f64, row-major (dataset).
    F64Matrix,
    /// 2-D f32, row-major (dataset): movie frames, where f64 would double the file.
    F32Matrix,
    /// 2-D u8, row-major (dataset): movie frames' classes.
    U8Matrix,
}

impl Kind {
    /// The number of dimensions an object of this kind has.
    pub fn rank(self) -> usize {
        match self {
            Kind::F64 | Kind::U64 | Kind::Str => 0,
            Kind::F64s | Kind::U64s | Kind::Strs => 1,
            Kind::F64Matrix | Kind::F32Matrix | Kind::U8Matrix => 2,
        }
    }

    /// Short name used in error messages and docs/layout.md (`f64`, `u64[]`, `str`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Kind::F64 => "f64",
            Kind::U64 => "u64",
            Kind::Str => "str",
            Kind::F64s => "f64[]",
            Kind::U64s => "u64[]",
            Kind::Strs => "str[]",
            Kind::F64Matrix => "f64[][]",
            Kind::F32Matrix => "f32[][]",
            Kind::U8Matrix => "u8[][]",
        }
    }
}

/// One dataset or attribute: its name inside its group and its kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Object {
    /// Name inside the group (no `/`).
    pub name: &'static str,
    /// What it holds.
    pub kind: Kind,
    /// Whether every file has it (false: written only in some cases, e.g.
    /// `steady/first_steady_sample` only when a steady state was found).
    pub required: bool,
}

pub(crate) const fn req(name: &'static str, kind: Kind) -> Object {
    Object {
        name,
        kind,
        required: true,
    }
}

/// An object only some files have (see [`Object::required`]).
pub(crate) const fn opt(name: &'static str, kind: Kind) -> Object {
    Object {
        name,
        kind,
        required: false,
    }
}

/// One group: its path from the root (`""` is the root) and what it contains.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GroupSchema {
    /// Path from the root without a leading `/` (`""`, `flux`, `ensemble/<e>`).
    pub path: &'static str,
    /// Its datasets.
    pub datasets: &'static [Object],
    /// Its attributes.
    pub attrs: &'static [Object],
}

impl GroupSchema {
    /// The first segment of its path: `ensemble` for `ensemble/<e>`, `""` for the root.
    pub fn top(&self) -> &'static str {
        self.path.split('/').next().unwrap_or("")
    }
}

/// The root attribute every file the project writes carries: the SHA-256 of all its other
/// objects (`store::digest`). Optional: files written before checksums lack it.
pub const CONTENT_SHA256: Object = opt("content_sha256", Kind::Str);

pub mod job;

/// Every group of a job file, in the order they are written.
pub const JOB_FILE: &[GroupSchema] = &[
    job::ROOT,
    job::FLUX,
    job::ENERGY,
    job::PDF,
    job::PROFILES,
    job::REGIMES,
    job::SPLIT_HOP,
    job::SPLIT_FREE_FLIGHT,
    job::SPLIT_PDF,
    job::SEGREGATION,
    job::GRAIN_STRESS,
    job::FLUID,
    job::STEADY,
    job::STATIONARITY,
    job::STOP,
    job::FRAMES,
    job::FINAL_STATE,
];

pub mod bed_age;
pub mod summary;

/// Every group of `summary.h5`.
pub const SUMMARY_FILE: &[GroupSchema] = &[
    summary::ROOT,
    summary::JOBS,
    summary::ENSEMBLE_GROUP,
    summary::FIT,
    summary::HEADLINE,
    summary::THRESHOLDS,
    bed_age::BED_AGE,
    bed_age::BED_AGE_FITS,
];

/// Objects of `movies.h5`: the movie clips a report shows, copied from the job files
pub mod movies;

/// Every group of `movies.h5`.
pub const MOVIES_FILE: &[GroupSchema] = &[movies::ROOT, movies::CLIP];

/// Whether a path segment is a placeholder (`<e>`, `<law>`).
pub fn is_placeholder(segment: &str) -> bool {
    segment.starts_with('<') && segment.ends_with('>')
}

/// The declared group whose path matches the concrete `path` (placeholders match any
/// segment), if any.
pub fn find_group<'a>(layout: &'a [GroupSchema], path: &str) -> Option<&'a GroupSchema> {
    layout.iter().find(|g| {
        let want: Vec<&str> = g.path.split('/').filter(|s| !s.is_empty()).collect();
        let have: Vec<&str> = path.split('/').filter(|s| !s.is_empty()).collect();
        want.len() == have.len()
            && want
                .iter()
                .zip(&have)
                .all(|(w, h)| is_placeholder(w) || w == h)
    })
}

/// Intermediate groups a layout implies (`fits`, `fits/<e>`, `ensemble`): they hold
/// nothing themselves.
pub fn is_parent(layout: &[GroupSchema], path: &str) -> bool {
    let have: Vec<&str> = path.split('/').filter(|s| !s.is_empty()).collect();
    layout.iter().any(|g| {
        let want: Vec<&str> = g.path.split('/').filter(|s| !s.is_empty()).collect();
        want.len() > have.len()
            && want
                .iter()
                .zip(&have)
                .all(|(w, h)| is_placeholder(w) || w == h)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_within_each_group() {
        for layout in [JOB_FILE, SUMMARY_FILE, MOVIES_FILE] {
            for g in layout {
                let mut names: Vec<&str> =
                    g.datasets.iter().chain(g.attrs).map(|o| o.name).collect();
                let n = names.len();
                names.sort_unstable();
                names.dedup();
                assert_eq!(names.len(), n, "duplicate name in group `{}`", g.path);
            }
        }
    }

    #[test]
    fn attributes_are_scalars_or_lists_and_datasets_are_arrays() {
        for layout in [JOB_FILE, SUMMARY_FILE, MOVIES_FILE] {
            for g in layout {
                for a in g.attrs {
                    assert!(
                        a.kind != Kind::F64Matrix && a.kind != Kind::U64s,
                        "{}",
                        a.name
                    );
                }
                for d in g.datasets {
                    assert!(d.kind.rank() >= 1, "{}/{} is a scalar", g.path, d.name);
                }
            }
        }
    }

    #[test]
    fn placeholders_match_any_label() {
        assert_eq!(
            find_group(SUMMARY_FILE, "fits/log;box.width=16/power").map(|g| g.path),
            Some("fits/<e>/<law>")
        );
        assert_eq!(find_group(JOB_FILE, "flux").map(|g| g.path), Some("flux"));
        assert!(find_group(JOB_FILE, "no_such_group").is_none());
        assert!(is_parent(SUMMARY_FILE, "fits/log"));
        assert!(!is_parent(SUMMARY_FILE, "jobs"));
    }
}
