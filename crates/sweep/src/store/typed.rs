//! The typed HDF5 helpers, the only way the store creates files and groups and writes
//! and reads objects: each `put_*` / `get_*` takes an [`Object`] of the schema, so a name comes
//! from the schema and its kind is checked (in debug builds). Also the file-level
//! operations every writer and reader starts with: [`create_file`] (time tracking off),
//! [`open_verified`] (content digest checked). Which objects a file must hold is
//! [`super::validate`]'s, and what value goes into each is the writers'.

use super::schema::{GroupSchema, Kind, Object};
use super::{digest, h5, StoreError};
use hdf5::types::VarLenUnicode;
use hdf5::{File, Group, Location};
use std::path::Path;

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

/// Creates a file with object time tracking off, so equal content gives equal objects.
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
