//! End-to-end checksums of the HDF5 files the project writes and later trusts (job files,
//! `summary.h5`, `movies.h5`): a SHA-256 over every group, dataset and attribute, stored in
//! the root attribute `content_sha256` when the file is written and recomputed when it is
//! read.
//!
//! Why a digest over the content and not HDF5's Fletcher-32 filter: the filter covers only
//! chunked datasets, while the numbers a sweep trusts most (`steady/@q_sat`, the
//! identity's `@params_hash`) are attributes, and a flipped byte in one of those passes
//! every structural check. The digest reads values through the library, so it does not
//! depend on how HDF5 lays out free space. Names are fed in sorted order with their kind,
//! shape and bytes, so two files with the same objects and values have the same digest.
//!
//! A file without the attribute was written before checksums existed: it reads as
//! [`Verified::Legacy`] and is trusted as before (the committed results were restamped;
//! job files of a sweep started with an older binary keep resuming). Owns only the digest;
//! which files are stamped is decided by their writers.

use super::schema::CONTENT_SHA256;
use hdf5::types::{FloatSize, IntSize, TypeDescriptor, VarLenUnicode};
use hdf5::{Container, File, Group, Location};
use sha2::{Digest, Sha256};

/// What checking a file's digest found, when it did not find a mismatch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verified {
    /// The stored digest matches the content.
    Match,
    /// The file carries no digest (written before checksums).
    Legacy,
}

/// The hex SHA-256 of everything in `file` but the root's `content_sha256`.
pub fn content_digest(file: &File) -> hdf5::Result<String> {
    let mut h = Sha256::new();
    feed_group(&mut h, file, "")?;
    Ok(hex(&h.finalize()))
}

/// Writes the digest of the file's current content into its root attribute (replacing an
/// earlier one). Called by writers last, before closing the file.
pub fn stamp(file: &File) -> hdf5::Result<()> {
    let d = content_digest(file)?;
    if file.attr(CONTENT_SHA256.name).is_ok() {
        file.delete_attr(CONTENT_SHA256.name)?;
    }
    super::put_str(file, &CONTENT_SHA256, &d)
}

/// Recomputes the digest and compares it with the stored one; `Err` names both.
pub fn verify(file: &File) -> Result<Verified, String> {
    let Ok(attr) = file.attr(CONTENT_SHA256.name) else {
        return Ok(Verified::Legacy);
    };
    let stored = attr
        .read_scalar::<VarLenUnicode>()
        .map_err(|e| format!("checksum attribute `content_sha256` unreadable ({e})"))?;
    let actual = content_digest(file).map_err(|e| format!("content unreadable ({e})"))?;
    if stored.as_str() == actual {
        Ok(Verified::Match)
    } else {
        Err(mismatch(stored.as_str(), &actual))
    }
}

/// The one wording of a failed check, shared with the checkpoint files: short digests, so
/// that the line stays readable in `sweep status`'s table.
pub fn mismatch(stored: &str, actual: &str) -> String {
    let short = |d: &str| d.chars().take(12).collect::<String>();
    format!(
        "checksum mismatch (stored {}…, content {}…): the file changed after it was written",
        short(stored),
        short(actual)
    )
}

fn feed_group(h: &mut Sha256, g: &Group, prefix: &str) -> hdf5::Result<()> {
    feed_attrs(h, g, prefix)?;
    let mut names = g.member_names()?;
    names.sort();
    for name in names {
        let path = format!("{prefix}/{name}");
        if let Ok(sub) = g.group(&name) {
            feed_str(h, "group");
            feed_str(h, &path);
            feed_group(h, &sub, &path)?;
        } else {
            let ds = g.dataset(&name)?;
            feed_str(h, "dataset");
            feed_str(h, &path);
            feed_container(h, &ds)?;
            feed_attrs(h, &ds, &path)?;
        }
    }
    Ok(())
}

fn feed_attrs(h: &mut Sha256, loc: &Location, prefix: &str) -> hdf5::Result<()> {
    let mut names = loc.attr_names()?;
    names.sort();
    for name in names {
        if prefix.is_empty() && name == CONTENT_SHA256.name {
            continue;
        }
        feed_str(h, "attribute");
        feed_str(h, &format!("{prefix}@{name}"));
        let attr = loc.attr(&name)?;
        feed_container(h, &attr)?;
    }
    Ok(())
}

/// Shape, element type and every value's bytes (little-endian; strings length-prefixed).
fn feed_container(h: &mut Sha256, c: &Container) -> hdf5::Result<()> {
    for n in c.shape() {
        h.update((n as u64).to_le_bytes());
    }
    let td = c.dtype()?.to_descriptor()?;
    feed_str(h, &td.to_string());
    match td {
        TypeDescriptor::Float(FloatSize::U8) => {
            c.read_raw::<f64>()?
                .iter()
                .for_each(|x| h.update(x.to_le_bytes()));
        }
        TypeDescriptor::Float(FloatSize::U4) => {
            c.read_raw::<f32>()?
                .iter()
                .for_each(|x| h.update(x.to_le_bytes()));
        }
        TypeDescriptor::Unsigned(IntSize::U8) => {
            c.read_raw::<u64>()?
                .iter()
                .for_each(|x| h.update(x.to_le_bytes()));
        }
        TypeDescriptor::Unsigned(IntSize::U1) => h.update(c.read_raw::<u8>()?),
        TypeDescriptor::VarLenUnicode => c
            .read_raw::<VarLenUnicode>()?
            .iter()
            .for_each(|s| feed_str(h, s.as_str())),
        // The writers use only the types above; another would be hashed by its type alone.
        _ => {}
    }
    Ok(())
}

fn feed_str(h: &mut Sha256, s: &str) {
    h.update((s.len() as u64).to_le_bytes());
    h.update(s.as_bytes());
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::create_file;

    fn scratch(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("digest-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d.join("f.h5")
    }

    fn write(path: &std::path::Path, q: f64) {
        let f = create_file(path).unwrap();
        let g = f.create_group("steady").unwrap();
        g.new_attr::<f64>()
            .create("q_sat")
            .unwrap()
            .write_scalar(&q)
            .unwrap();
        g.new_dataset::<f64>()
            .shape(3)
            .create("q")
            .unwrap()
            .write_raw(&[1.0, 2.0, q])
            .unwrap();
        stamp(&f).unwrap();
    }

    #[test]
    fn a_stamped_file_verifies_and_an_altered_value_does_not() {
        let p = scratch("alter");
        write(&p, 3.0);
        assert_eq!(verify(&File::open(&p).unwrap()), Ok(Verified::Match));
        let f = File::open_rw(&p).unwrap();
        f.group("steady")
            .unwrap()
            .attr("q_sat")
            .unwrap()
            .write_scalar(&3.0000001)
            .unwrap();
        drop(f);
        let e = verify(&File::open(&p).unwrap()).unwrap_err();
        assert!(e.starts_with("checksum mismatch"), "{e}");
    }

    #[test]
    fn the_digest_depends_on_values_not_on_the_write() {
        let (a, b, c) = (scratch("a"), scratch("b"), scratch("c"));
        write(&a, 3.0);
        write(&b, 3.0);
        write(&c, -3.0);
        let d = |p| content_digest(&File::open(p).unwrap()).unwrap();
        assert_eq!(d(&a), d(&b));
        assert_ne!(d(&a), d(&c));
    }

    #[test]
    fn a_file_without_a_digest_is_legacy() {
        let p = scratch("legacy");
        create_file(&p).unwrap().create_group("flux").unwrap();
        assert_eq!(verify(&File::open(&p).unwrap()), Ok(Verified::Legacy));
    }
}
