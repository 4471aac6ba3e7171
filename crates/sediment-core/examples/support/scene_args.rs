//! The scene of the sleeping diagnostics (`rattle`, `churn`) from their first two arguments.
use sediment_core::{perf, Profile, Scenario};

/// The standard scene at t_c = 1e-5 (the shipped TC time, as in the speed table) for the
/// arguments PROFILE (`log`, else parabolic) and U.
pub fn standard_scene_from(profile: &str, u: &str) -> Scenario {
    let profile = if profile == "log" {
        Profile::Log
    } else {
        Profile::Parabolic
    };
    let mut s = perf::standard_scene(profile, u.parse().expect("U"));
    s.collision.t_c = 1e-5;
    s
}
