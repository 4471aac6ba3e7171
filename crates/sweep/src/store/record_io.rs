//! Records through the schema: writes an engine record ([`sediment_core::record`]) into
//! the group its schema entry declares, each field as the dataset or attribute of its name,
//! and reads a group back into fields. One path for every record, so a new observable needs
//! its schema entry and no writing or reading code of its own.
//!
//! Owns only that mapping. A field the schema does not declare, or declares as another
//! kind, is a programming error (the schema tests hold every record to its group), and
//! panics with both names.

use super::schema::{GroupSchema, Kind, Object};
use super::{
    get_attr_f64s, get_f64, get_f64s, get_str, get_u64, get_u64s, put_attr_f64s, put_f64, put_f64s,
    put_str, put_u64, put_u64s, schema_group,
};
use hdf5::File;
use sediment_core::record::{FieldMap, Record, Value};

/// Writes `record` as the group `g` of `file`.
pub(crate) fn write_record(file: &File, g: &GroupSchema, record: &impl Record) -> hdf5::Result<()> {
    let group = schema_group(file, g)?;
    for (name, value) in record.fields() {
        let (o, dataset) = declared(g, name);
        match (value, dataset) {
            (Value::F64(x), false) => put_f64(&group, o, x)?,
            (Value::U64(x), false) => put_u64(&group, o, x)?,
            (Value::Str(x), false) => put_str(&group, o, &x)?,
            (Value::F64s(x), false) => put_attr_f64s(&group, o, &x)?,
            (Value::F64s(x), true) => put_f64s(&group, o, &x)?,
            (Value::U64s(x), true) => put_u64s(&group, o, &x)?,
            (v, _) => panic!(
                "field `{name}` holds {} but `{}/{name}` is declared {}",
                v.kind_name(),
                g.path,
                o.kind.name()
            ),
        }
    }
    Ok(())
}

/// The object `name` of group `g`, and whether it is a dataset.
fn declared(g: &GroupSchema, name: &str) -> (&'static Object, bool) {
    if let Some(o) = g.datasets.iter().find(|o| o.name == name) {
        return (o, true);
    }
    match g.attrs.iter().find(|o| o.name == name) {
        Some(o) => (o, false),
        None => panic!("field `{name}` is not declared in group `{}`", g.path),
    }
}

/// Every object of group `g` that `file` holds, by name (an optional one absent is left
/// out: the record's own reader decides whether it may be).
pub(crate) fn read_fields(file: &File, g: &GroupSchema) -> hdf5::Result<FieldMap> {
    let group = file.group(g.path)?;
    let mut map = FieldMap::default();
    for o in g.datasets {
        if group.dataset(o.name).is_ok() {
            let v = match o.kind {
                Kind::F64s => Value::F64s(get_f64s(&group, o)?),
                Kind::U64s => Value::U64s(get_u64s(&group, o)?),
                k => panic!(
                    "`{}/{}`: {} is not a record's dataset",
                    g.path,
                    o.name,
                    k.name()
                ),
            };
            map.0.insert(o.name.to_string(), v);
        }
    }
    for o in g.attrs {
        if group.attr(o.name).is_ok() {
            let v = match o.kind {
                Kind::F64 => Value::F64(get_f64(&group, o)?),
                Kind::U64 => Value::U64(get_u64(&group, o)?),
                Kind::Str => Value::Str(get_str(&group, o)?),
                Kind::F64s => Value::F64s(get_attr_f64s(&group, o)?),
                k => panic!(
                    "`{}/{}`: {} is not a record's attribute",
                    g.path,
                    o.name,
                    k.name()
                ),
            };
            map.0.insert(o.name.to_string(), v);
        }
    }
    Ok(map)
}

/// Reads group `g` of `file` as a record of type `R`.
pub(crate) fn read_record<R: Record>(file: &File, g: &GroupSchema) -> hdf5::Result<R> {
    let map = read_fields(file, g)?;
    R::from_fields(&map).map_err(|e| hdf5::Error::from(format!("`{}`: {e}", g.path)))
}

#[cfg(test)]
mod tests {
    use super::super::schema::{job, GroupSchema};
    use sediment_core::record::Record;
    use sediment_core::{
        EnergySeries, FluidFeedback, FluxSeries, FluxSplit, GrainStress, HeightProfiles,
        RegimeSeries, SegregationSeries, SplitCriterion,
    };

    /// The names a record writes, sorted.
    fn names(r: &impl Record) -> Vec<&'static str> {
        let mut v: Vec<&str> = r.fields().into_iter().map(|(n, _)| n).collect();
        v.sort_unstable();
        v
    }

    fn declared(g: &GroupSchema) -> Vec<&'static str> {
        let mut v: Vec<&str> = g.datasets.iter().chain(g.attrs).map(|o| o.name).collect();
        v.sort_unstable();
        v
    }

    #[test]
    fn every_record_writes_exactly_its_groups_objects() {
        let split = FluxSplit::none("");
        for c in SplitCriterion::ALL {
            let g = job::split_group(c);
            assert_eq!(g.path, format!("regimes/{}", c.name()));
            assert_eq!(names(&split), declared(g), "{}", g.path);
        }
        assert_eq!(names(&RegimeSeries::off()), declared(&job::REGIMES));
        let stress = GrainStress {
            y_edges: vec![],
            tau: vec![],
            tau_stderr: vec![],
            duration: 0.0,
            definition: String::new(),
        };
        assert_eq!(names(&stress), declared(&job::GRAIN_STRESS));
        assert_eq!(names(&FluidFeedback::default()), declared(&job::FLUID));
        assert_eq!(names(&FluxSeries::default()), declared(&job::FLUX));
        assert_eq!(names(&EnergySeries::default()), declared(&job::ENERGY));
        assert_eq!(names(&HeightProfiles::default()), declared(&job::PROFILES));
        assert_eq!(
            names(&SegregationSeries::off()),
            declared(&job::SEGREGATION)
        );
    }
}
