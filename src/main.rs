//! The `brdfnorm` command: parses arguments, calls the library, renders, and maps the outcome to
//! an exit code — 0 all checks passed, 1 a check failed or an internal failure, 2 bad input.

mod cli;

use std::process::ExitCode;

use brdfnorm::{Error, report};
use clap::Parser;
use cli::args::Cli;

fn main() -> ExitCode {
    // SAFETY: no other thread exists yet, so none is using GMP.
    unsafe { cli::select_gmp_kernels() };
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) if !e.use_stderr() => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("{}", cli::clap_error_line(&e));
            return ExitCode::from(2);
        }
    };
    let request = match cli::request::Request::from_command(cli.command) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("brdfnorm: {e}");
            return ExitCode::from(2);
        }
    };
    match cli::commands::run(request) {
        Ok(code) => ExitCode::from(code),
        Err(e) => {
            let text = match &e {
                Error::Document { path, source } => report::document_error_text(path, source),
                other => other.to_string(),
            };
            eprintln!("brdfnorm: {text}");
            ExitCode::from(e.exit_code())
        }
    }
}
