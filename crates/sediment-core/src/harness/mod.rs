//! Harnesses for `sweep bench` and this crate's tests, compiled only with the `harness`
//! feature: the benchmark scenes and timing loops ([`perf`]), the stress scenes with their
//! checked run loop ([`stress`]) and the O(N²) diagnostics they check the engine with
//! ([`inspect`]). Not the engine's API.

pub mod inspect;
pub mod perf;
pub mod stress;
