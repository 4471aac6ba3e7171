//! Value parsers for the command line's named choices of the engine (a velocity profile, a
//! numerics preset): each error lists the allowed names, as clap shows it under the flag.
//! The names themselves are the engine's ([`Profile::name`], [`Numerics::name`]).

use sediment_core::{Numerics, Profile};

/// `--profile NAME`.
pub fn parse_profile(s: &str) -> Result<Profile, String> {
    Profile::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = Profile::ALL.iter().map(|p| p.name()).collect();
        format!("unknown profile {s:?}; allowed: {}", names.join(", "))
    })
}

/// `--numerics NAME`.
pub fn parse_numerics(s: &str) -> Result<Numerics, String> {
    Numerics::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = Numerics::ALL.iter().map(|n| n.name()).collect();
        format!(
            "unknown numerics preset {s:?}; allowed: {}",
            names.join(", ")
        )
    })
}
