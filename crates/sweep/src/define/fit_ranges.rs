//! Fit ranges: which u* each flux law is fitted over, per profile (the profile's own
//! range, else the sweep's, else the whole grid), and the check that each range is well
//! formed, names a known law and holds enough grid points for the law's parameters.

use super::format::{field_err, DefError, FitRange, SweepDef};
use crate::laws::Law;

pub(super) fn fit_range_of(def: &SweepDef, profile: &str, law: Law) -> FitRange {
    def.profiles
        .get(profile)
        .and_then(|g| g.fits.get(law.name()))
        .or_else(|| def.fits.get(law.name()))
        .copied()
        .unwrap_or_default()
}

/// Whether `law` is fitted on `profile`'s ensembles: every law that is not
/// [`Law::opt_in`], and an opt-in one where the profile's `fits` or the sweep's names it.
pub(super) fn fits_law(def: &SweepDef, profile: &str, law: Law) -> bool {
    !law.opt_in()
        || def.fits.contains_key(law.name())
        || def
            .profiles
            .get(profile)
            .is_some_and(|g| g.fits.contains_key(law.name()))
}

/// Law names known, ranges well formed, and enough grid points in each range of each
/// profile for the law's parameters plus one (the fitter needs a degree of freedom).
pub(super) fn check_fits(def: &SweepDef) -> Result<(), DefError> {
    let allowed = || {
        Law::ALL
            .iter()
            .map(|l| format!("`{}`", l.name()))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let sections = std::iter::once(("fits".to_string(), &def.fits)).chain(
        def.profiles
            .iter()
            .map(|(p, g)| (format!("profiles.{p}.fits"), &g.fits)),
    );
    for (where_, fits) in sections {
        for (name, range) in fits {
            let field = format!("{where_}.{name}");
            if !Law::ALL.iter().any(|l| l.name() == name) {
                return Err(field_err(
                    field,
                    format!("unknown law; allowed: {}", allowed()),
                ));
            }
            for (end, v) in [
                ("u_star_min", range.u_star_min),
                ("u_star_max", range.u_star_max),
            ] {
                if let Some(v) = v.filter(|v| !(v.is_finite() && *v >= 0.0)) {
                    return Err(field_err(
                        format!("{field}.{end}"),
                        format!("{v}: must be finite and >= 0"),
                    ));
                }
            }
            if range.lo() > range.hi() {
                return Err(field_err(
                    field,
                    format!(
                        "u_star_min {} is above u_star_max {}",
                        range.lo(),
                        range.hi()
                    ),
                ));
            }
        }
    }
    for (profile, grid) in &def.profiles {
        for law in Law::ALL {
            let range = fit_range_of(def, profile, law);
            if range == FitRange::default() {
                continue;
            }
            let n = grid.u_star.iter().filter(|&&u| range.contains(u)).count();
            let need = law.param_names().len() + 1;
            if n < need {
                let field = if grid.fits.contains_key(law.name()) {
                    format!("profiles.{profile}.fits.{}", law.name())
                } else {
                    format!("fits.{}", law.name())
                };
                return Err(field_err(
                    field,
                    format!(
                        "u* in [{}, {}] holds {n} of profile {profile}'s grid points; the {} law has {} parameters and needs at least {need}",
                        range.lo(),
                        range.hi(),
                        law.name(),
                        need - 1
                    ),
                ));
            }
        }
    }
    Ok(())
}
