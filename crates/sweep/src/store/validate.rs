//! Layout validation: [`validate_layout`] checks that a file holds every required object
//! of a [`schema`] layout with its declared kind (placeholder groups expanded to the
//! groups present), and [`objects`] lists what a file holds so tests can check that a
//! writer writes nothing undeclared. Reads only names, kinds and readability, never values
//! ([`super::dump()`] does).

use super::schema::{self, GroupSchema, Kind, Object};
use super::{h5, StoreError};
use hdf5::types::{FloatSize, IntSize, TypeDescriptor, VarLenUnicode};
use hdf5::{File, Group};
use std::path::Path;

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
                if found.is_some_and(|ds| !readable(&ds, o.kind)) {
                    let shown = object_path(&p, o.name, false);
                    return Err(format!("dataset `{shown}` is unreadable"));
                }
            }
        }
    }
    Ok(())
}

/// Whether a dataset's values read back as its kind: a truncated file can have the header
/// but not the data.
fn readable(ds: &hdf5::Dataset, kind: Kind) -> bool {
    match kind {
        Kind::U64s => ds.read_raw::<u64>().is_ok(),
        Kind::Strs => ds.read_raw::<VarLenUnicode>().is_ok(),
        Kind::F32Matrix => ds.read_raw::<f32>().is_ok(),
        Kind::U8Matrix => ds.read_raw::<u8>().is_ok(),
        _ => ds.read_raw::<f64>().is_ok(),
    }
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
