//! The command line's own parts: argument definitions, their validation into requests, clap
//! errors as one line, progress display.

pub mod args;
pub mod commands;
pub mod progress;
pub mod request;

/// The environment variable that keeps GMP's own choice of kernels when set to `gmp`.
pub const GMP_KERNELS_VAR: &str = "BRDFNORM_GMP_KERNELS";

/// Lets [`brdfnorm::numeric::gmp_kernels::select`] install GMP's Zen loops where GMP 6.3 does
/// not recognise the processor, unless `BRDFNORM_GMP_KERNELS=gmp` asks for GMP's own choice
/// (to measure the difference, or to rule it out). The outputs are the same either way.
///
/// # Safety
///
/// As for `select`: no other thread may be using GMP, so call it first in `main`.
pub unsafe fn select_gmp_kernels() {
    if std::env::var_os(GMP_KERNELS_VAR).is_some_and(|v| v == "gmp") {
        return;
    }
    // SAFETY: passed on to the caller.
    unsafe {
        brdfnorm::numeric::gmp_kernels::select();
    }
}

/// A clap error as the one line `brdfnorm: …` the README promises, with clap's "did you mean"
/// when it has one; help and version requests are not errors and print as clap renders them.
pub fn clap_error_line(e: &clap::Error) -> String {
    use clap::error::ErrorKind;
    use clap::error::{ContextKind, ContextValue};
    if matches!(
        e.kind(),
        ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        let names: Vec<String> = <args::Cli as clap::CommandFactory>::command()
            .get_subcommands()
            .map(|c| c.get_name().to_string())
            .collect();
        return format!(
            "brdfnorm: a command is required: {}; see 'brdfnorm --help'",
            names.join(", ")
        );
    }
    let rendered = e.render().to_string();
    // The message, with the lines it introduces when it ends in a colon (the missing arguments).
    let mut lines = rendered
        .lines()
        .map(str::trim)
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("tip:"))
        .filter(|l| !l.is_empty());
    let mut first = lines
        .next()
        .unwrap_or("invalid arguments")
        .trim_start_matches("error: ")
        .to_string();
    if first.ends_with(':') {
        let rest: Vec<&str> = lines.collect();
        first = format!("{first} {}", rest.join(", "));
    }
    let suggestion = [
        ContextKind::SuggestedValue,
        ContextKind::SuggestedArg,
        ContextKind::SuggestedSubcommand,
    ]
    .into_iter()
    .find_map(|k| match e.get(k) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        Some(ContextValue::Strings(v)) if !v.is_empty() => Some(v.join("' or '")),
        _ => None,
    });
    let valid = match e.get(ContextKind::ValidValue) {
        Some(ContextValue::Strings(v)) if !v.is_empty() => {
            format!(" (expected one of: {})", v.join(", "))
        }
        _ => String::new(),
    };
    match suggestion {
        Some(s) => format!("brdfnorm: {first}{valid}; did you mean '{s}'?"),
        None => format!("brdfnorm: {first}{valid}; see 'brdfnorm --help'"),
    }
}
