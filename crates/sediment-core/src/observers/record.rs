//! A finished observable as named values: the one shape in which an observer's typed
//! record leaves the engine for storage.
//!
//! Owns [`Value`], the [`Record`] trait (a typed record listed as `(name, value)` fields
//! and rebuilt from them) and the [`record_fields!`](crate::record_fields) macro that
//! implements it for a plain struct. It does not know where the values go: the sweep crate's
//! schema declares, per group, each field's kind and whether it is a dataset or an
//! attribute, and writes and reads every record through that one path.

use std::collections::BTreeMap;
use thiserror::Error;

/// One stored value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A scalar (l0, t0 units as the field's doc says).
    F64(f64),
    /// A count or an index.
    U64(u64),
    /// Words: a definition, a name.
    Str(String),
    /// A series or a profile.
    F64s(Vec<f64>),
    /// Counts per bin.
    U64s(Vec<u64>),
}

impl Value {
    /// The kind's short name, for errors (`f64`, `u64`, `str`, `f64[]`, `u64[]`).
    pub fn kind_name(&self) -> &'static str {
        match self {
            Value::F64(_) => "f64",
            Value::U64(_) => "u64",
            Value::Str(_) => "str",
            Value::F64s(_) => "f64[]",
            Value::U64s(_) => "u64[]",
        }
    }
}

/// A record's fields in declaration order.
pub type Fields = Vec<(&'static str, Value)>;

/// A field missing from, or of the wrong kind in, what a record is rebuilt from.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RecordError {
    /// The field is absent.
    #[error("field `{0}` is missing")]
    Missing(&'static str),
    /// The field holds another kind.
    #[error("field `{name}` holds {found}, not {wanted}")]
    Kind {
        /// The field.
        name: &'static str,
        /// What it holds.
        found: &'static str,
        /// What the record wants.
        wanted: &'static str,
    },
}

/// Values by field name, as read back from storage.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FieldMap(pub BTreeMap<String, Value>);

impl FieldMap {
    /// The field `name` as a `T`.
    pub fn get<T: FromValue>(&self, name: &'static str) -> Result<T, RecordError> {
        let v = self.0.get(name).ok_or(RecordError::Missing(name))?;
        T::from_value(v).ok_or(RecordError::Kind {
            name,
            found: v.kind_name(),
            wanted: T::KIND,
        })
    }
}

impl FromIterator<(String, Value)> for FieldMap {
    fn from_iter<I: IntoIterator<Item = (String, Value)>>(iter: I) -> Self {
        FieldMap(iter.into_iter().collect())
    }
}

/// A typed record that is stored field by field.
pub trait Record: Sized {
    /// Its fields, each with its value.
    fn fields(&self) -> Fields;
    /// The record again from its fields.
    fn from_fields(map: &FieldMap) -> Result<Self, RecordError>;
}

/// A field type a record can hold.
pub trait IntoValue {
    /// The value stored.
    fn into_value(self) -> Value;
}

/// A field type a record can be rebuilt with.
pub trait FromValue: Sized {
    /// The kind's short name ([`Value::kind_name`]).
    const KIND: &'static str;
    /// The field from a stored value (`None`: another kind).
    fn from_value(v: &Value) -> Option<Self>;
}

macro_rules! value_kind {
    ($t:ty, $variant:ident, $kind:literal) => {
        impl IntoValue for $t {
            fn into_value(self) -> Value {
                Value::$variant(self)
            }
        }
        impl FromValue for $t {
            const KIND: &'static str = $kind;
            fn from_value(v: &Value) -> Option<Self> {
                match v {
                    Value::$variant(x) => Some(x.clone()),
                    _ => None,
                }
            }
        }
    };
}

value_kind!(f64, F64, "f64");
value_kind!(u64, U64, "u64");
value_kind!(String, Str, "str");
value_kind!(Vec<f64>, F64s, "f64[]");
value_kind!(Vec<u64>, U64s, "u64[]");

/// Implements [`Record`] for a struct whose listed fields are all its fields, each of a
/// type with [`IntoValue`] and [`FromValue`]; the field's name is its stored name.
#[macro_export]
macro_rules! record_fields {
    ($ty:ty { $($field:ident),* $(,)? }) => {
        impl $crate::observers::record::Record for $ty {
            fn fields(&self) -> $crate::observers::record::Fields {
                use $crate::observers::record::IntoValue;
                vec![$((stringify!($field), self.$field.clone().into_value())),*]
            }
            fn from_fields(
                map: &$crate::observers::record::FieldMap,
            ) -> Result<Self, $crate::observers::record::RecordError> {
                Ok(Self { $($field: map.get(stringify!($field))?),* })
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq)]
    struct Probe {
        a: f64,
        n: u64,
        words: String,
        series: Vec<f64>,
    }
    crate::record_fields!(Probe {
        a,
        n,
        words,
        series
    });

    #[test]
    fn a_record_comes_back_from_its_fields_bit_for_bit() {
        let p = Probe {
            a: f64::NAN,
            n: 7,
            words: "w".into(),
            series: vec![1.0, -0.0, f64::INFINITY],
        };
        let map: FieldMap = p
            .fields()
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect();
        let back = Probe::from_fields(&map).unwrap();
        assert!(back.a.is_nan());
        assert_eq!((back.n, &back.words), (7, &p.words));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back.series), bits(&p.series));
    }

    #[test]
    fn a_missing_or_mistyped_field_is_named() {
        let mut map = FieldMap::default();
        map.0.insert("a".into(), Value::U64(1));
        assert_eq!(
            Probe::from_fields(&map),
            Err(RecordError::Kind {
                name: "a",
                found: "u64",
                wanted: "f64"
            })
        );
        map.0.insert("a".into(), Value::F64(1.0));
        assert_eq!(Probe::from_fields(&map), Err(RecordError::Missing("n")));
    }
}
