//! How a measured number is written, everywhere it is shown (the report, the tables
//! `sweep aggregate` prints): a value with four significant digits and no float noise, and
//! `value ± error` with the value rounded to the error's second significant digit.

/// A number with four significant digits and no float noise; `—` for NaN, `∞` for
/// infinities.
pub fn num(v: f64) -> String {
    if v.is_nan() {
        return "—".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞" } else { "−∞" }.into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let magnitude = v.abs();
    if !(1e-3..1e5).contains(&magnitude) {
        return format!("{v:.3e}");
    }
    let decimals = (3 - magnitude.log10().floor() as i32).max(0) as usize;
    trim(format!("{v:.decimals$}"))
}

fn trim(text: String) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// `value ± error`, the value rounded to the error's second significant digit.
pub fn pm(value: f64, error: f64) -> String {
    if !value.is_finite() {
        return num(value);
    }
    if !(error.is_finite() && error > 0.0) {
        return format!("{} ± {}", num(value), num(error));
    }
    if error > 1e3 * value.abs().max(f64::MIN_POSITIVE) && error >= 1e5 {
        // A parameter the data do not pin: the value to four digits, the error in powers.
        return format!("{} ± {error:.1e}", num(value));
    }
    let magnitude = value.abs().max(error);
    if !(1e-3..1e5).contains(&magnitude) {
        return format!("{value:.3e} ± {error:.1e}");
    }
    let decimals = (1 - error.log10().floor() as i32).max(0) as usize;
    format!("{value:.decimals$} ± {error:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_tidy() {
        assert_eq!(num(0.1 + 0.2), "0.3");
        assert_eq!(num(f64::NAN), "—");
        assert_eq!(num(f64::INFINITY), "∞");
        assert_eq!(num(12345.678), "12346");
        assert_eq!(num(2.5e-7), "2.500e-7");
        assert_eq!(pm(2.71234, 0.0123), "2.712 ± 0.012");
        assert_eq!(pm(1234.4, 56.0), "1234 ± 56");
        assert_eq!(pm(1e-6, 2e-7), "1.000e-6 ± 2.0e-7");
        assert_eq!(pm(2.8132, 4.6e7), "2.813 ± 4.6e7");
    }
}
