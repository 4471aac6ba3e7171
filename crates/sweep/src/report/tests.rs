use super::inline_svg;
use super::overview::reading;
use super::plots::{belongs_to, owner};
use crate::figures;
use sediment_core::scenario::Profile;
use sediment_core::Scenario;

#[test]
fn the_reading_names_the_base_and_the_drag_magnitude() {
    let mut s = Scenario::default();
    assert_eq!(
        reading(&s),
        "log profile, κ = 0.4 (the natural log), y0 = 0.5; quadratic drag, C_D ρ_f/ρ_p = 0.0667"
    );
    s.fluid.kappa = 0.921;
    s.drag.cd_rho = 0.65;
    assert!(reading(&s).contains("κ = 0.921 (the base-10 reading, 0.4 ln 10)"));
    assert!(reading(&s).ends_with("C_D ρ_f/ρ_p = 0.65"));
    s.fluid.profile = Profile::Parabolic;
    assert_eq!(
        reading(&s),
        "parabolic profile, y0 = 0.5; linear drag, γ = 1"
    );
}

#[test]
fn an_inlined_svg_has_no_prolog_and_no_url() {
    let file = "<?xml version=\"1.0\"?>\n<svg width=\"960\" height=\"640\" viewBox=\"0 0 960 640\" xmlns=\"http://www.w3.org/2000/svg\">\n<text>q</text>\n</svg>\n";
    let s = inline_svg(file);
    assert!(s.starts_with("<svg width=\"960\""), "{s}");
    assert!(!s.contains("http"), "{s}");
    assert!(s.contains("<text>q</text>"));
}

#[test]
fn figures_are_matched_to_their_ensemble_not_to_a_longer_label() {
    assert!(belongs_to("flux_law_log_loglog", "flux_law_", "log"));
    assert!(belongs_to("pdf_log", "pdf_", "log"));
    assert!(!belongs_to("pdf_log_box.width-16", "pdf_", "log_box"));
    assert!(belongs_to(
        "pdf_log_box.width-16",
        "pdf_",
        "log_box.width-16"
    ));
    assert!(!belongs_to("flux_law_logx_linear", "flux_law_", "log"));
    let keys = ["log".to_string(), figures::slug("log;drag.cd_rho=0.2")];
    assert_eq!(
        owner("flux_t_log_drag.cd-rho-0.2_u1", "flux_t_", &keys),
        Some("log_drag.cd-rho-0.2")
    );
    assert_eq!(owner("flux_t_log_u1", "flux_t_", &keys), Some("log"));
    assert_eq!(owner("pdf_parabolic", "pdf_", &keys), None);
}
