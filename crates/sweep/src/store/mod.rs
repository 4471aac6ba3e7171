//! The only module that touches HDF5: the one schema of the layout ([`schema`]), job files
//! ([`job_file`]), the summary file ([`summary`]), validation against the schema, and a
//! canonical dump used to compare files.
//!
//! Every file is written through [`crate::atomic`] (temporary name, fsync,
//! rename). Object time tracking is off (HDF5 would otherwise stamp every group and
//! dataset with its creation time), so two writes of the same content give the same
//! datasets and attributes; byte equality of whole files is not promised (HDF5 may lay out
//! free space differently), which is why [`dump`] exists. The layout is documented in
//! docs/layout.md, one row per object, whose tables a test checks against [`schema`].
//! Every file is stamped with its content checksum last ([`digest`]) and verified by every
//! reader ([`open_verified`]).
//!
//! The typed helpers below are the only way objects are written and read: each takes a
//! [`schema::Object`], so a name comes from the schema and its kind is checked.

pub mod columns;
pub mod digest;
pub mod job_file;
pub mod movies;
pub(crate) mod record_io;
pub mod schema;
pub mod summary;

pub use job_file::{
    read_job, read_job_bed, read_job_frames, read_job_regimes, read_job_seconds,
    read_job_split_series, read_job_stop, validate_job, write_job, write_job_with_bed, JobMeta,
    JobRecord, SplitSeries,
};
pub use summary::{
    group_name, headline_col, read_summary, write_summary, EnsembleTable, FitRecord, HeadlineRow,
    RegimesTable, SplitTable, StationarityTables, Summary, SummaryJobs,
};

use hdf5::types::{FloatSize, IntSize, TypeDescriptor, VarLenUnicode};
use hdf5::{File, Group, Location};
use schema::{GroupSchema, Kind, Object};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why a file could not be written, read or accepted.
#[derive(Debug, Error)]
pub enum StoreError {
    /// The HDF5 library refused.
    // Messages show the underlying error, so it is not also a `source` (anyhow's `{:#}`
    // would print it twice).
    #[error("{}: {}", path.display(), crate::one_line::hdf5_brief(&error.to_string()))]
    Hdf5 {
        /// The file.
        path: PathBuf,
        /// The library's error.
        error: hdf5::Error,
    },
    /// A file system operation failed.
    #[error("{path}: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        error: std::io::Error,
    },
    /// The file opened but does not hold what the schema requires.
    #[error("{path}: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is missing or wrong.
        reason: String,
    },
}

impl From<std::io::Error> for StoreError {
    fn from(error: std::io::Error) -> Self {
        StoreError::Io {
            path: PathBuf::new(),
            error,
        }
    }
}

pub(crate) fn h5(path: &Path) -> impl Fn(hdf5::Error) -> StoreError + '_ {
    move |error| StoreError::Hdf5 {
        path: path.to_path_buf(),
        error,
    }
}

/// Opens a file the project wrote for reading, after checking its content digest
/// ([`digest`]): a file whose values changed after it was written is
/// [`StoreError::Invalid`] with the reason, never read. Legacy files without a digest open.
pub(crate) fn open_verified(path: &Path) -> Result<File, StoreError> {
    let file = File::open(path).map_err(h5(path))?;
    digest::verify(&file).map_err(|reason| StoreError::Invalid {
        path: path.to_path_buf(),
        reason,
    })?;
    Ok(file)
}

pub(crate) fn create_file(path: &Path) -> hdf5::Result<File> {
    File::with_options()
        .with_fcpl(|p| p.obj_track_times(false))
        .create(path)
}

/// Creates the group at `path` (one segment, below `parent`).
pub(crate) fn new_group(parent: &Group, name: &str) -> hdf5::Result<Group> {
    parent
        .create_group_builder()
        .obj_track_times(false)
        .create(name)
}

/// Creates the group of a schema entry without placeholders (`flux`, `jobs`).
pub(crate) fn schema_group(file: &File, g: &GroupSchema) -> hdf5::Result<Group> {
    debug_assert!(!g.path.is_empty() && !g.path.contains('<'), "{}", g.path);
    new_group(file, g.path)
}

fn kind_is(o: &Object, k: Kind) {
    debug_assert_eq!(o.kind, k, "`{}` is declared as {:?}", o.name, o.kind);
}

fn vlen(s: &str) -> hdf5::Result<VarLenUnicode> {
    s.parse::<VarLenUnicode>()
        .map_err(|e| hdf5::Error::from(format!("string not storable: {e}")))
}

pub(crate) fn put_f64(loc: &Location, o: &Object, v: f64) -> hdf5::Result<()> {
    kind_is(o, Kind::F64);
    loc.new_attr::<f64>().create(o.name)?.write_scalar(&v)
}

pub(crate) fn put_u64(loc: &Location, o: &Object, v: u64) -> hdf5::Result<()> {
    kind_is(o, Kind::U64);
    loc.new_attr::<u64>().create(o.name)?.write_scalar(&v)
}

pub(crate) fn put_str(loc: &Location, o: &Object, s: &str) -> hdf5::Result<()> {
    kind_is(o, Kind::Str);
    loc.new_attr::<VarLenUnicode>()
        .create(o.name)?
        .write_scalar(&vlen(s)?)
}

pub(crate) fn put_attr_strs(loc: &Location, o: &Object, items: &[String]) -> hdf5::Result<()> {
    kind_is(o, Kind::Strs);
    let v: Vec<VarLenUnicode> = items.iter().map(|s| vlen(s)).collect::<hdf5::Result<_>>()?;
    loc.new_attr::<VarLenUnicode>()
        .shape(v.len())
        .create(o.name)?
        .write_raw(&v)
}

pub(crate) fn put_attr_f64s(loc: &Location, o: &Object, v: &[f64]) -> hdf5::Result<()> {
    kind_is(o, Kind::F64s);
    loc.new_attr::<f64>()
        .shape(v.len())
        .create(o.name)?
        .write_raw(v)
}

pub(crate) fn put_f64s(g: &Group, o: &Object, v: &[f64]) -> hdf5::Result<()> {
    kind_is(o, Kind::F64s);
    g.new_dataset::<f64>()
        .shape(v.len())
        .create(o.name)?
        .write_raw(v)
}

pub(crate) fn put_f64_matrix(
    g: &Group,
    o: &Object,
    rows: usize,
    cols: usize,
    v: &[f64],
) -> hdf5::Result<()> {
    kind_is(o, Kind::F64Matrix);
    g.new_dataset::<f64>()
        .shape((rows, cols))
        .create(o.name)?
        .write_raw(v)
}

/// A row-major `rows × cols` matrix of an element type the kind of `o` names (f32, u8).
pub(crate) fn put_matrix<T: hdf5::H5Type>(
    g: &Group,
    o: &Object,
    rows: usize,
    cols: usize,
    v: &[T],
) -> hdf5::Result<()> {
    debug_assert!(matches!(
        o.kind,
        Kind::F32Matrix | Kind::U8Matrix | Kind::F64Matrix
    ));
    g.new_dataset::<T>()
        .shape((rows, cols))
        .create(o.name)?
        .write_raw(v)
}

/// A row-major matrix and its column count.
pub(crate) fn get_matrix<T: hdf5::H5Type>(g: &Group, o: &Object) -> hdf5::Result<(Vec<T>, usize)> {
    let ds = g.dataset(o.name)?;
    let cols = ds.shape().get(1).copied().unwrap_or(0);
    Ok((ds.read_raw::<T>()?, cols))
}

pub(crate) fn put_u64s(g: &Group, o: &Object, v: &[u64]) -> hdf5::Result<()> {
    kind_is(o, Kind::U64s);
    g.new_dataset::<u64>()
        .shape(v.len())
        .create(o.name)?
        .write_raw(v)
}

pub(crate) fn put_strs(g: &Group, o: &Object, items: &[String]) -> hdf5::Result<()> {
    kind_is(o, Kind::Strs);
    let v: Vec<VarLenUnicode> = items.iter().map(|s| vlen(s)).collect::<hdf5::Result<_>>()?;
    g.new_dataset::<VarLenUnicode>()
        .shape(v.len())
        .create(o.name)?
        .write_raw(&v)
}

pub(crate) fn get_f64(loc: &Location, o: &Object) -> hdf5::Result<f64> {
    kind_is(o, Kind::F64);
    loc.attr(o.name)?.read_scalar::<f64>()
}

pub(crate) fn get_u64(loc: &Location, o: &Object) -> hdf5::Result<u64> {
    kind_is(o, Kind::U64);
    loc.attr(o.name)?.read_scalar::<u64>()
}

pub(crate) fn get_str(loc: &Location, o: &Object) -> hdf5::Result<String> {
    kind_is(o, Kind::Str);
    Ok(loc
        .attr(o.name)?
        .read_scalar::<VarLenUnicode>()?
        .as_str()
        .to_string())
}

pub(crate) fn get_attr_strs(loc: &Location, o: &Object) -> hdf5::Result<Vec<String>> {
    kind_is(o, Kind::Strs);
    Ok(loc
        .attr(o.name)?
        .read_raw::<VarLenUnicode>()?
        .iter()
        .map(|s| s.as_str().to_string())
        .collect())
}

pub(crate) fn get_attr_f64s(loc: &Location, o: &Object) -> hdf5::Result<Vec<f64>> {
    kind_is(o, Kind::F64s);
    loc.attr(o.name)?.read_raw::<f64>()
}

pub(crate) fn get_f64s(g: &Group, o: &Object) -> hdf5::Result<Vec<f64>> {
    kind_is(o, Kind::F64s);
    g.dataset(o.name)?.read_raw::<f64>()
}

/// A row-major matrix and its number of columns.
pub(crate) fn get_f64_matrix(g: &Group, o: &Object) -> hdf5::Result<(Vec<f64>, usize)> {
    kind_is(o, Kind::F64Matrix);
    let ds = g.dataset(o.name)?;
    let cols = ds.shape().get(1).copied().unwrap_or(0);
    Ok((ds.read_raw::<f64>()?, cols))
}

pub(crate) fn get_u64s(g: &Group, o: &Object) -> hdf5::Result<Vec<u64>> {
    kind_is(o, Kind::U64s);
    g.dataset(o.name)?.read_raw::<u64>()
}

pub(crate) fn get_strs(g: &Group, o: &Object) -> hdf5::Result<Vec<String>> {
    kind_is(o, Kind::Strs);
    Ok(g.dataset(o.name)?
        .read_raw::<VarLenUnicode>()?
        .iter()
        .map(|s| s.as_str().to_string())
        .collect())
}

/// The kind an HDF5 container actually has, if it is one the schema knows.
fn actual_kind(c: &hdf5::Container) -> Option<Kind> {
    let td = c.dtype().ok()?.to_descriptor().ok()?;
    let rank = c.ndim();
    Some(match (td, rank) {
        (TypeDescriptor::Float(FloatSize::U8), 0) => Kind::F64,
        (TypeDescriptor::Unsigned(IntSize::U8), 0) => Kind::U64,
        (TypeDescriptor::VarLenUnicode, 0) => Kind::Str,
        (TypeDescriptor::Float(FloatSize::U8), 1) => Kind::F64s,
        (TypeDescriptor::Unsigned(IntSize::U8), 1) => Kind::U64s,
        (TypeDescriptor::VarLenUnicode, 1) => Kind::Strs,
        (TypeDescriptor::Float(FloatSize::U8), 2) => Kind::F64Matrix,
        (TypeDescriptor::Float(FloatSize::U4), 2) => Kind::F32Matrix,
        (TypeDescriptor::Unsigned(IntSize::U1), 2) => Kind::U8Matrix,
        _ => return None,
    })
}

/// The concrete group paths of a declared one: placeholders expanded to the groups present.
fn instances(file: &File, path: &str) -> hdf5::Result<Vec<String>> {
    let mut paths = vec![String::new()];
    for seg in path.split('/').filter(|s| !s.is_empty()) {
        let mut next = Vec::new();
        for p in &paths {
            if schema::is_placeholder(seg) {
                let parent = if p.is_empty() {
                    file.as_group()?
                } else {
                    file.group(p)?
                };
                for name in parent.member_names()? {
                    if parent.group(&name).is_ok() {
                        next.push(join_path(p, &name));
                    }
                }
            } else {
                next.push(join_path(p, seg));
            }
        }
        paths = next;
    }
    Ok(paths)
}

fn join_path(parent: &str, name: &str) -> String {
    if parent.is_empty() {
        name.to_string()
    } else {
        format!("{parent}/{name}")
    }
}

/// How an object is named in messages: `flux/t`, `steady/@q_sat`, `@job_id`.
pub fn object_path(group: &str, name: &str, attr: bool) -> String {
    let at = if attr { "@" } else { "" };
    if group.is_empty() {
        format!("{at}{name}")
    } else {
        format!("{group}/{at}{name}")
    }
}

/// Checks that `file` holds every required object of `layout` with its declared kind;
/// the error says which object is missing or of the wrong kind.
pub fn validate_layout(file: &File, layout: &[GroupSchema]) -> Result<(), String> {
    for g in layout {
        // A group of optional objects alone may be absent (one added after files exist).
        let optional = g.datasets.iter().chain(g.attrs).all(|o| !o.required);
        if optional && !schema::is_placeholder(g.path) && file.group(g.path).is_err() {
            continue;
        }
        let paths =
            instances(file, g.path).map_err(|_| format!("group `{}` is missing", g.path))?;
        for p in paths {
            let group = if p.is_empty() {
                file.as_group().map_err(|e| e.to_string())?
            } else {
                file.group(&p)
                    .map_err(|_| format!("group `{p}` is missing"))?
            };
            for o in g.attrs {
                let found = group.attr(o.name).ok();
                check_object(found.as_deref(), o, &object_path(&p, o.name, true))?;
            }
            for o in g.datasets {
                let found = group.dataset(o.name).ok();
                check_object(found.as_deref(), o, &object_path(&p, o.name, false))?;
                if let Some(ds) = found {
                    // A truncated file can have the header but not the data.
                    let readable = match o.kind {
                        Kind::U64s => ds.read_raw::<u64>().is_ok(),
                        Kind::Strs => ds.read_raw::<VarLenUnicode>().is_ok(),
                        Kind::F32Matrix => ds.read_raw::<f32>().is_ok(),
                        Kind::U8Matrix => ds.read_raw::<u8>().is_ok(),
                        _ => ds.read_raw::<f64>().is_ok(),
                    };
                    if !readable {
                        let shown = object_path(&p, o.name, false);
                        return Err(format!("dataset `{shown}` is unreadable"));
                    }
                }
            }
        }
    }
    Ok(())
}

fn check_object(found: Option<&hdf5::Container>, o: &Object, path: &str) -> Result<(), String> {
    let what = if path.contains('@') {
        "attribute"
    } else {
        "dataset"
    };
    let shown = path.replace('@', "");
    match found {
        None if o.required => Err(format!("{what} `{shown}` is missing")),
        None => Ok(()),
        Some(c) => match actual_kind(c) {
            Some(k) if k == o.kind => Ok(()),
            other => Err(format!(
                "{what} `{shown}` is {} where the layout has {}",
                other.map_or("of an unknown type", Kind::name),
                o.kind.name()
            )),
        },
    }
}

/// Every object present in a file as `(group path, name, is attribute)`, sorted; used
/// by tests to check that a writer writes nothing the schema does not declare.
pub fn objects(path: &Path) -> Result<Vec<(String, String, bool)>, StoreError> {
    fn walk(g: &Group, prefix: &str, out: &mut Vec<(String, String, bool)>) -> hdf5::Result<()> {
        for a in g.attr_names()? {
            out.push((prefix.to_string(), a, true));
        }
        for name in g.member_names()? {
            let p = join_path(prefix, &name);
            if let Ok(sub) = g.group(&name) {
                walk(&sub, &p, out)?;
            } else {
                out.push((prefix.to_string(), name.clone(), false));
                for a in g.dataset(&name)?.attr_names()? {
                    out.push((p.clone(), a, true));
                }
            }
        }
        Ok(())
    }
    let file = File::open(path).map_err(h5(path))?;
    let mut out = Vec::new();
    walk(&file, "", &mut out).map_err(h5(path))?;
    out.sort();
    Ok(out)
}

/// Every group, dataset and attribute of an HDF5 file as sorted `path = value` lines,
/// floats as exact bit patterns: two files with equal dumps hold identical numbers.
/// Entries whose last path component is in `skip` (e.g. `wall_seconds`) are left out, and
/// then so is the root's `content_sha256`, which covers them.
pub fn dump(path: &Path, skip: &[&str]) -> Result<Vec<String>, StoreError> {
    let file = File::open(path).map_err(h5(path))?;
    let mut lines = Vec::new();
    dump_group(&file, "", skip, &mut lines).map_err(h5(path))?;
    lines.sort();
    Ok(lines)
}

fn dump_group(g: &Group, prefix: &str, skip: &[&str], lines: &mut Vec<String>) -> hdf5::Result<()> {
    dump_attrs(g, prefix, skip, lines)?;
    for name in g.member_names()? {
        if skip.contains(&name.as_str()) {
            continue;
        }
        let path = format!("{prefix}/{name}");
        if let Ok(sub) = g.group(&name) {
            lines.push(format!("{path} (group)"));
            dump_group(&sub, &path, skip, lines)?;
        } else {
            let ds = g.dataset(&name)?;
            let values = format_container(&ds)?;
            lines.push(format!("{path} {:?} = {values}", ds.shape()));
            dump_attrs(&ds, &path, skip, lines)?;
        }
    }
    Ok(())
}

fn dump_attrs(
    loc: &Location,
    prefix: &str,
    skip: &[&str],
    lines: &mut Vec<String>,
) -> hdf5::Result<()> {
    for name in loc.attr_names()? {
        let digest_of_skipped =
            prefix.is_empty() && !skip.is_empty() && name == schema::CONTENT_SHA256.name;
        if skip.contains(&name.as_str()) || digest_of_skipped {
            continue;
        }
        let a = loc.attr(&name)?;
        lines.push(format!("{prefix}@{name} = {}", format_container(&a)?));
    }
    Ok(())
}

fn format_container(c: &hdf5::Container) -> hdf5::Result<String> {
    Ok(match c.dtype()?.to_descriptor()? {
        TypeDescriptor::Float(FloatSize::U8) => join(
            c.read_raw::<f64>()?
                .iter()
                .map(|x| format!("{:016x}", x.to_bits())),
        ),
        TypeDescriptor::Unsigned(IntSize::U8) => {
            join(c.read_raw::<u64>()?.iter().map(u64::to_string))
        }
        TypeDescriptor::Float(FloatSize::U4) => join(
            c.read_raw::<f32>()?
                .iter()
                .map(|x| format!("{:08x}", x.to_bits())),
        ),
        TypeDescriptor::Unsigned(IntSize::U1) => {
            join(c.read_raw::<u8>()?.iter().map(u8::to_string))
        }
        TypeDescriptor::VarLenUnicode => join(
            c.read_raw::<VarLenUnicode>()?
                .iter()
                .map(|s| format!("{:?}", s.as_str())),
        ),
        other => format!("<{other}>"),
    })
}

fn join(items: impl Iterator<Item = String>) -> String {
    items.collect::<Vec<_>>().join(",")
}

#[cfg(test)]
pub(crate) mod schema_tests {
    //! The schema is the layout: writers write exactly the declared objects, validation
    //! rejects a file missing any required one (naming it), what validates reads, and the
    //! tables of docs/layout.md list exactly the schema's names and kinds.
    use super::job_file::tests::{bed, meta, output, scratch};
    use super::schema::{self, GroupSchema};
    use super::summary::FluxSeriesTable;
    use super::*;
    use std::collections::BTreeSet;

    type Entry = (String, String, bool);

    /// Every object of a file must be declared (placeholders matching any label).
    fn assert_all_declared(path: &Path, layout: &[GroupSchema]) {
        for (group, name, attr) in objects(path).unwrap() {
            let g = schema::find_group(layout, &group)
                .unwrap_or_else(|| panic!("group `{group}` of {name} is not in the schema"));
            let list = if attr { g.attrs } else { g.datasets };
            assert!(
                list.iter().any(|o| o.name == name),
                "`{}` is written but not declared",
                object_path(&group, &name, attr)
            );
        }
    }

    fn present(path: &Path) -> BTreeSet<Entry> {
        objects(path).unwrap().into_iter().collect()
    }

    #[test]
    fn a_job_file_holds_exactly_the_declared_objects_and_reads_back() {
        let d = scratch("schema-job");
        let mut quiet = output();
        quiet.steady = None;
        quiet.flux = None;
        for (i, out) in [output(), quiet].iter().enumerate() {
            let p = d.join(format!("j{i}.h5"));
            write_job_with_bed(&p, &meta(), out, &bed()).unwrap();
            assert_all_declared(&p, schema::JOB_FILE);
            let have = present(&p);
            for g in schema::JOB_FILE {
                for (o, attr) in g
                    .attrs
                    .iter()
                    .map(|o| (o, true))
                    .chain(g.datasets.iter().map(|o| (o, false)))
                {
                    let e = (g.path.to_string(), o.name.to_string(), attr);
                    assert!(!o.required || have.contains(&e), "{e:?} not written");
                }
            }
            validate_job(&p, "abc").unwrap();
            read_job(&p).unwrap();
            read_job_stop(&p).unwrap();
        }
    }

    #[test]
    fn validation_names_every_missing_required_object() {
        // The drift this schema ends: a file that validates must also read.
        let d = scratch("schema-missing");
        let p = d.join("j.h5");
        for g in schema::JOB_FILE {
            for (o, attr) in g
                .attrs
                .iter()
                .map(|o| (o, true))
                .chain(g.datasets.iter().map(|o| (o, false)))
            {
                write_job_with_bed(&p, &meta(), &output(), &bed()).unwrap();
                {
                    let f = File::open_rw(&p).unwrap();
                    let loc = if g.path.is_empty() {
                        f.as_group().unwrap()
                    } else if let Ok(loc) = f.group(g.path) {
                        loc
                    } else {
                        // A group the file may lack (all optional, e.g. `grain_stress`
                        // of a run without it).
                        assert!(!o.required, "{} is absent", g.path);
                        continue;
                    };
                    if attr {
                        loc.delete_attr(o.name).unwrap();
                    } else {
                        loc.unlink(o.name).unwrap();
                    }
                    // As if written without it (not altered after writing), but for the
                    // checksum itself, whose absence is a legacy file.
                    if o.name != schema::CONTENT_SHA256.name {
                        digest::stamp(&f).unwrap();
                    }
                }
                let shown = object_path(g.path, o.name, false);
                match validate_job(&p, "abc") {
                    Err(e) => {
                        assert!(o.required, "optional {shown} rejected: {e}");
                        assert!(
                            e.to_string().contains(&format!("`{shown}` is missing")),
                            "{e}"
                        );
                    }
                    Ok(()) => {
                        assert!(!o.required, "a file without {shown} validates");
                        read_job(&p).unwrap();
                    }
                }
                std::fs::remove_file(&p).unwrap();
            }
        }
    }

    #[test]
    fn an_object_of_the_wrong_kind_is_rejected() {
        let d = scratch("schema-kind");
        let p = d.join("j.h5");
        write_job(&p, &meta(), &output()).unwrap();
        {
            let f = File::open_rw(&p).unwrap();
            f.delete_attr("events").unwrap();
            f.new_attr::<f64>()
                .create("events")
                .unwrap()
                .write_scalar(&1.0)
                .unwrap();
        }
        let e = validate_job(&p, "abc").unwrap_err().to_string();
        assert!(
            e.contains("`events` is f64 where the layout has u64"),
            "{e}"
        );
    }

    pub(crate) fn summary() -> Summary {
        let nan = f64::NAN;
        Summary {
            sweep_name: "t".into(),
            fingerprint: "ff".into(),
            jobs_total: 3,
            jobs: SummaryJobs {
                job_id: vec!["a".into(), "b".into()],
                profile: vec!["log".into(); 2],
                ensemble: vec!["log;box.width=16".into(); 2],
                u_star: vec![1.0, 2.0],
                seed: vec![5, 6],
                seed_index: vec![0, 0],
                q_sat: vec![0.5, 1.5],
                q_sat_stderr: vec![0.1, 0.2],
                transient_length: vec![1.0, 2.0],
                t_stop: vec![4.0, 4.0],
                stop_reason: vec!["max_time".into(); 2],
                wall_seconds: vec![1.0, 1.0],
                engine_version: vec!["0.1.0".into(); 2],
                git_commit: vec!["abc".into(); 2],
            },
            ensembles: vec![EnsembleTable {
                label: "log;box.width=16".into(),
                u_star: vec![1.0, 2.0],
                q_mean: vec![0.5, 1.5],
                q_sem: vec![0.1, 0.2],
                n_seeds: vec![1, 1],
                transient_mean: vec![1.0, 2.0],
                t_stop_mean: vec![4.0, 4.0],
                n_converged: vec![0, 0],
                n_runs: vec![1, 1],
                pdf_edges: vec![0.0, 1.0, 2.0],
                pdf: vec![0.5, 0.5, 0.25, 0.75],
                pdf_outside: vec![0.0, 0.125],
                flux: FluxSeriesTable {
                    cols: 3,
                    first_seed: vec![0, 0],
                    t: vec![0.0, 1.0, 2.0, 0.0, 1.0, nan],
                    q_first: vec![0.1, 0.2, 0.3, 0.4, 0.5, nan],
                    n_first: vec![3, 2],
                    q_mean: vec![0.1, 0.2, 0.3, 0.4, 0.5, nan],
                    n_mean: vec![3, 2],
                },
                regimes: RegimesTable {
                    splits: [
                        SplitTable {
                            q_creep_mean: vec![0.3, 0.2],
                            q_creep_sem: vec![0.01, 0.02],
                            q_saltation_mean: vec![0.2, 1.3],
                            q_saltation_sem: vec![0.02, 0.05],
                            saltation_fraction: vec![0.4, 1.3 / 1.5],
                            saltation_onset_u_star: 1.2,
                            saltation_onset_u_star_err: 0.05,
                            all_saltating_u_star: 2.1,
                            all_saltating_u_star_err: 0.3,
                            ..SplitTable::default()
                        },
                        SplitTable {
                            q_creep_mean: vec![0.4, 0.5],
                            q_creep_sem: vec![0.01, 0.02],
                            q_saltation_mean: vec![0.1, 1.0],
                            q_saltation_sem: vec![0.01, 0.03],
                            saltation_fraction: vec![0.2, 2.0 / 3.0],
                            saltation_onset_u_star: 1.6,
                            saltation_onset_u_star_err: 0.1,
                            all_saltating_u_star: 2.5,
                            all_saltating_u_star_err: 0.2,
                            share_mean: vec![0.05, 0.3],
                            share_sem: vec![0.01, 0.02],
                            onset_by_number_u_star: nan,
                            onset_by_number_u_star_err: nan,
                            all_by_number_u_star: nan,
                            all_by_number_u_star_err: nan,
                        },
                        SplitTable {
                            q_creep_mean: vec![0.5, 0.1],
                            q_creep_sem: vec![0.01, 0.02],
                            q_saltation_mean: vec![0.0, 1.4],
                            q_saltation_sem: vec![nan, 0.05],
                            saltation_fraction: vec![0.0, 1.4 / 1.5],
                            saltation_onset_u_star: 1.1,
                            saltation_onset_u_star_err: nan,
                            all_saltating_u_star: 1.9,
                            all_saltating_u_star_err: 0.1,
                            share_mean: vec![0.0, 0.8],
                            share_sem: vec![nan, 0.05],
                            onset_by_number_u_star: 1.6,
                            onset_by_number_u_star_err: 0.2,
                            all_by_number_u_star: nan,
                            all_by_number_u_star_err: nan,
                        },
                    ],
                    lead_criterion: "hop".into(),
                    density_y_edges: vec![0.0, 1.0, 2.0],
                    hop_density: [
                        vec![1.0, 0.0, 0.5, 0.0],
                        vec![0.2, 0.1, 0.3, 0.2],
                        vec![0.0, 0.01, 0.05, 0.1],
                    ],
                    pdf_height_edges: vec![0.0, 8.0, 16.0],
                    pdf_by_height: vec![0.4, 0.5, 0.1, 0.0, 0.2, 0.7, 0.05, 0.05],
                    grain_stress_y_edges: vec![0.0, 1.0, 2.0],
                    grain_stress_tau: vec![1.0, 0.2, 60.0, 9.0],
                    grain_stress_tau_sem: vec![0.1, 0.02, 1.0, 0.5],
                    segregation_mean: vec![0.3, 0.9],
                    segregation_sem: vec![0.05, 0.07],
                    top_hits_mean: vec![0.0, 0.25],
                },
            }],
            fits: vec![FitRecord {
                ensemble: "log;box.width=16".into(),
                law: "power".into(),
                formula: "q = a u*^b".into(),
                params: vec!["a".into(), "b".into()],
                values: vec![1.0, 2.0],
                stderr: vec![0.1, 0.2],
                chi2_red: 1.1,
                dof: 0,
                n_points: 2,
                u_star_min: 1.0,
                u_star_max: 2.0,
                requested_u_star_min: f64::NEG_INFINITY,
                requested_u_star_max: 1.5,
                flag: Some("2 points above u_t for 2 parameters".into()),
            }],
            headline: vec![HeadlineRow {
                ensemble: "log;box.width=16".into(),
                values: std::array::from_fn(|k| if k == 3 { nan } else { k as f64 * 0.5 }),
            }],
            bursts: None,
            stationarity: None,
            thresholds: Vec::new(),
        }
    }

    #[test]
    fn a_summary_holds_exactly_the_declared_objects_and_reads_back_equal() {
        let d = scratch("schema-summary");
        let p = d.join("summary.h5");
        let s = summary();
        write_summary(&p, &s).unwrap();
        assert_all_declared(&p, schema::SUMMARY_FILE);
        let back = read_summary(&p).unwrap();
        // NaN padding is not equal to itself: compare bit patterns through the dump.
        assert_eq!(format!("{back:?}"), format!("{s:?}"));
        assert_eq!(
            back.ensembles[0].flux.row(1),
            (&[0.0, 1.0][..], &[0.4, 0.5][..], &[0.4, 0.5][..])
        );
        let f = File::open_rw(&p).unwrap();
        f.group("ensemble/log;box.width=16")
            .unwrap()
            .unlink("flux_t")
            .unwrap();
        // A file of an older layout (written so, not altered after).
        f.as_group().unwrap().delete_attr("content_sha256").unwrap();
        drop(f);
        let e = read_summary(&p).unwrap_err().to_string();
        assert!(
            e.contains("`ensemble/log;box.width=16/flux_t` is missing"),
            "{e}"
        );
    }

    /// A table row's cells, split at the `|` that are not escaped as `\|`.
    fn cells(line: &str) -> Vec<String> {
        let mut cells = vec![String::new()];
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '\\' if chars.peek() == Some(&'|') => {
                    chars.next();
                    cells.last_mut().unwrap().push('|');
                }
                '|' => cells.push(String::new()),
                _ => cells.last_mut().unwrap().push(c),
            }
        }
        cells.into_iter().map(|c| c.trim().to_string()).collect()
    }

    /// `(group, name, is attribute, kind as written)` of the table under the heading
    /// `## {heading}` of docs/layout.md: one row per object, `| group | name | kind |
    /// meaning |`, the kind written `dataset `f64[]`` or `attribute `str?``. A row in
    /// another form, without a meaning, or listed twice fails here.
    fn layout_table(doc: &str, heading: &str) -> BTreeSet<(String, String, bool, String)> {
        let mut lines = doc.lines();
        lines
            .find(|l| l.trim_end() == format!("## {heading}"))
            .unwrap_or_else(|| panic!("docs/layout.md lacks the heading `## {heading}`"));
        let table: Vec<&str> = lines
            .skip_while(|l| !l.starts_with('|'))
            .take_while(|l| l.starts_with('|'))
            .collect();
        assert!(
            table.len() > 2,
            "docs/layout.md: no table under `## {heading}`"
        );
        assert_eq!(
            cells(table[0])[1..5],
            ["group", "name", "kind", "meaning"],
            "docs/layout.md: the table under `## {heading}` must have the columns group, name, kind, meaning"
        );
        let mut rows = BTreeSet::new();
        for line in &table[2..] {
            let c = cells(line);
            assert!(
                c.len() == 6 && c[0].is_empty() && c[5].is_empty(),
                "docs/layout.md, `## {heading}`: not a four-cell row: {line}"
            );
            let code = |cell: &str| -> String {
                cell.strip_prefix('`')
                    .and_then(|x| x.strip_suffix('`'))
                    .unwrap_or_else(|| {
                        panic!("docs/layout.md: `{cell}` is not in backticks: {line}")
                    })
                    .to_string()
            };
            let group = code(&c[1]);
            let group = group.trim_start_matches('/').to_string();
            let name = code(&c[2]);
            let (what, kind) = c[3]
                .split_once(' ')
                .unwrap_or_else(|| panic!("docs/layout.md: kind `{}` in {line}", c[3]));
            let attr = match what {
                "dataset" => false,
                "attribute" => true,
                other => {
                    panic!("docs/layout.md: `{other}` is neither dataset nor attribute: {line}")
                }
            };
            assert!(
                !c[4].is_empty(),
                "docs/layout.md: a row without a meaning: {line}"
            );
            assert!(
                rows.insert((group, name, attr, code(kind.trim()))),
                "docs/layout.md, `## {heading}`: listed twice: {line}"
            );
        }
        rows
    }

    fn schema_table(layout: &[GroupSchema]) -> BTreeSet<(String, String, bool, String)> {
        let mut rows = BTreeSet::new();
        for g in layout {
            for (list, attr) in [(g.datasets, false), (g.attrs, true)] {
                for o in list {
                    let opt = if o.required { "" } else { "?" };
                    rows.insert((
                        g.path.to_string(),
                        o.name.to_string(),
                        attr,
                        format!("{}{opt}", o.kind.name()),
                    ));
                }
            }
        }
        rows
    }

    /// docs/layout.md, where the layout is documented for users.
    const LAYOUT_DOC: &str = include_str!("../../../../docs/layout.md");

    #[test]
    fn the_layout_tables_list_exactly_the_schema() {
        let mut wrong = Vec::new();
        for (heading, layout) in [
            ("Job files: `jobs/<id>.h5`", schema::JOB_FILE),
            ("`summary.h5`", schema::SUMMARY_FILE),
            ("`movies.h5`", schema::MOVIES_FILE),
        ] {
            let doc = layout_table(LAYOUT_DOC, heading);
            let schema = schema_table(layout);
            let missing: Vec<_> = schema.difference(&doc).collect();
            let extra: Vec<_> = doc.difference(&schema).collect();
            if !(missing.is_empty() && extra.is_empty()) {
                wrong.push(format!(
                    "`## {heading}` (group, name, is attribute, kind):\n  in the schema, not in the doc: \
                     {missing:?}\n  in the doc, not in the schema: {extra:?}"
                ));
            }
        }
        assert!(
            wrong.is_empty(),
            "docs/layout.md against crates/sweep/src/store/schema/:\n{}",
            wrong.join("\n")
        );
    }

    #[test]
    fn the_layout_parser_reads_rows_and_sees_a_changed_kind() {
        let doc = "## `t.h5`\n\ntext\n\n| group | name | kind | meaning |\n| --- | --- | --- | --- |\n\
                   | `/` | `a` | attribute `str?` | a \\| b |\n| `g/<e>` | `d` | dataset `f64[][]` | d |\n\nafter\n| x |\n";
        let rows = layout_table(doc, "`t.h5`");
        let want: BTreeSet<_> = [
            ("".to_string(), "a".to_string(), true, "str?".to_string()),
            (
                "g/<e>".to_string(),
                "d".to_string(),
                false,
                "f64[][]".to_string(),
            ),
        ]
        .into();
        assert_eq!(rows, want);
        let changed = doc.replace("attribute `str?`", "attribute `str`");
        assert_ne!(layout_table(&changed, "`t.h5`"), want);
        let twice = doc.replace(
            "| d |\n",
            "| d |\n| `g/<e>` | `d` | dataset `f64[][]` | again |\n",
        );
        assert!(std::panic::catch_unwind(|| layout_table(&twice, "`t.h5`")).is_err());
        let no_meaning = doc.replace("| d |\n", "|  |\n");
        assert!(std::panic::catch_unwind(|| layout_table(&no_meaning, "`t.h5`")).is_err());
    }
}
