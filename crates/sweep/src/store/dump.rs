//! The canonical dump: every group, dataset and attribute of an HDF5 file as sorted text
//! lines, floats as bit patterns, so that two files can be compared for identical content
//! (HDF5 does not promise byte-equal files). Owns the formatting of values; checks nothing
//! against the schema ([`super::validate`] does).

use super::schema;
use super::{h5, StoreError};
use hdf5::types::{FloatSize, IntSize, TypeDescriptor, VarLenUnicode};
use hdf5::{File, Group, Location};
use std::path::Path;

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
