//! The `brdfnorm` command: parses arguments, calls the library, prints, maps outcomes to exit codes
//! (0 all checks passed, 1 a check failed, 2 bad input or an environment problem).

use std::io::{IsTerminal, Write};
use std::process::ExitCode;

use brdfnorm::lobe::{Exponent, Lobe, closed};
use brdfnorm::{Quantity, report, verify};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

#[derive(Parser)]
#[command(
    name = "brdfnorm",
    version,
    about = "Derive and verify the energy-normalization factors of specular lobes, exactly."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check, for every lobe and integer n in a range, that the closed form and direct integration
    /// agree exactly and that the correctly rounded digits match an independent big-float evaluation.
    #[command(
        after_help = "Examples:\n  brdfnorm verify\n  brdfnorm verify --lobe blinn-phong-brdf --n -8..=64 --digits 100\n  brdfnorm verify --n 0..=10000 --json > report.json\n\nExit status: 0 all checks passed, 1 a check failed, 2 bad input."
    )]
    Verify {
        /// Lobe to check (repeatable): phong, phong-brdf, blinn-phong-brdf, blinn-phong. Default: all.
        #[arg(long = "lobe", value_name = "LOBE", value_parser = parse_lobe)]
        lobes: Vec<Lobe>,
        /// Exponent range A..=B.
        #[arg(
            long,
            value_name = "A..=B",
            default_value = "0..=256",
            allow_hyphen_values = true
        )]
        n: String,
        /// Significant digits of the big-float checks.
        #[arg(long, default_value_t = 50)]
        digits: u64,
        /// Print one JSON document instead of the table.
        #[arg(long)]
        json: bool,
    },
    /// Derive a lobe's closed form step by step with the symbolic kernel, checking every step
    /// symbolically for all n, exactly for each integer n in a range, and numerically at real n.
    #[command(
        after_help = "Examples:\n  brdfnorm derive blinn-phong-brdf\n  brdfnorm derive phong --n 5            # each step's exact value at n = 5\n  brdfnorm derive blinn-phong --n -2      # ln 2 at the exceptional exponent\n  brdfnorm derive blinn-phong-brdf --format latex > bp.tex\n\nExit status: 0 every step holds, 1 a step is false, 2 bad input."
    )]
    Derive {
        /// The lobe: phong, phong-brdf, blinn-phong-brdf or blinn-phong.
        #[arg(value_parser = parse_lobe)]
        lobe: Lobe,
        /// Output format: text, markdown, latex or json.
        #[arg(long, default_value = "text", value_parser = ["text", "markdown", "latex", "json"])]
        format: String,
        /// Also show each step's exact value at this integer n.
        #[arg(long, allow_hyphen_values = true)]
        n: Option<String>,
        /// Integer range of the exact check.
        #[arg(
            long = "exact",
            value_name = "A..=B",
            default_value = "-8..=64",
            allow_hyphen_values = true
        )]
        exact: String,
    },
    /// Check derivations written in the .deriv format, line by line: each line must equal the one
    /// before it (symbolically when both are in the kernel's class, else exactly per integer n,
    /// else numerically), and the first false step is reported with a witness n.
    #[command(
        after_help = "Examples:\n  brdfnorm check examples/derivations/*.deriv\n  brdfnorm check my-notes.deriv --n 0..=1000 --digits 40\n  brdfnorm check my-notes.deriv --json\n\nThe format is described in docs/deriv-format.md.\nExit status: 0 every step holds, 1 a step is false, 2 a file cannot be read or parsed."
    )]
    Check {
        /// The files.
        #[arg(required = true)]
        files: Vec<std::path::PathBuf>,
        /// Integer range of the exact check (clipped to the file's domain).
        #[arg(
            long,
            value_name = "A..=B",
            default_value = "-8..=64",
            allow_hyphen_values = true
        )]
        n: String,
        /// Digits of the numeric check.
        #[arg(long, default_value_t = 30)]
        digits: u64,
        /// Print one JSON document instead of text.
        #[arg(long)]
        json: bool,
        /// Seed of the numeric sample points (default: drawn from the OS; printed in the report).
        #[arg(long)]
        seed: Option<u64>,
        /// The weakest check that confirms a step: symbolic, exact or numeric.
        #[arg(long, default_value = "numeric", value_parser = ["symbolic", "exact", "numeric"])]
        require: String,
        /// The exponent's domain for every chain, overriding the file's: 'real > -1',
        /// 'integer >= 0'.
        #[arg(long, allow_hyphen_values = true)]
        domain: Option<String>,
    },
    /// Time every way of computing J(n) = ∫₀¹ f(t) dt — the quadrature rules along their cost
    /// ladders, the exact route and the closed form — and score the correct digits; write CSV,
    /// JSON and SVG charts.
    #[command(
        after_help = "Examples:\n  brdfnorm bench\n  brdfnorm bench --lobe phong --n 1,10,100,1000 --method gauss-kronrod --method tanh-sinh-f64\n  brdfnorm bench --digits 50,100,1000 --out bench-out --json > points.json\n\nWrites DIR/points.csv, DIR/points.json, DIR/digits-vs-time-<lobe>-n<N>.svg,\nDIR/digits-vs-n-<lobe>.svg and DIR/claimed-vs-actual.svg."
    )]
    Bench {
        /// Lobe (repeatable). Default: blinn-phong-brdf.
        #[arg(long = "lobe", value_name = "LOBE", value_parser = parse_lobe)]
        lobes: Vec<Lobe>,
        /// Exponents, comma-separated integers ≥ 0.
        #[arg(long, default_value = "10,1000")]
        n: String,
        /// Digit targets of the arbitrary-precision methods, comma-separated.
        #[arg(long, default_value = "50,100,1000")]
        digits: String,
        /// Method (repeatable). Default: all.
        #[arg(long = "method", value_name = "METHOD")]
        methods: Vec<String>,
        /// Output directory.
        #[arg(long, default_value = "bench-out")]
        out: std::path::PathBuf,
        /// Repeats per point (best time kept).
        #[arg(long, default_value_t = 3)]
        repeats: u32,
        /// Print the points as one JSON document.
        #[arg(long)]
        json: bool,
    },
    /// Print the normalization factor F(n) (or the energy E(n)) correctly rounded, or exactly;
    /// or as a shader constant or lookup table, correctly rounded to f32/f64.
    #[command(
        after_help = "Examples:\n  brdfnorm factor blinn-phong-brdf --n 37\n  brdfnorm factor blinn-phong-brdf --n 37 --format glsl\n  brdfnorm factor blinn-phong-brdf --table 0..=255 --format hlsl\n  brdfnorm factor phong --n 10 --format rust --type f64\n  brdfnorm factor blinn-phong-brdf --n 1 --exact      # (15/4 − 15/8·√2)/π\n  brdfnorm factor blinn-phong --n -2 --exact          # 1/(π·(4·ln 2))\n  brdfnorm factor blinn-phong-brdf --n -1.999999999999 --digits 40\n\nn is read exactly as typed (a decimal or a fraction is a rational, never rounded through f64)."
    )]
    Factor {
        /// The lobe: phong, phong-brdf, blinn-phong-brdf or blinn-phong.
        #[arg(value_parser = parse_lobe)]
        lobe: Lobe,
        /// The exponent: an integer, a decimal (-1.5, 2e-12) or a fraction (3/2).
        #[arg(long, allow_hyphen_values = true, required_unless_present = "table")]
        n: Option<String>,
        /// Significant digits, correctly rounded.
        #[arg(long, default_value_t = 50)]
        digits: u64,
        /// Print the exact value (integer n only) instead of digits.
        #[arg(long, conflicts_with_all = ["format", "table"])]
        exact: bool,
        /// Print the energy E(n) rather than the factor F(n) = 1/E(n).
        #[arg(long, conflicts_with_all = ["format", "table"])]
        energy: bool,
        /// Emit F(n) correctly rounded to the target type, as a value or a source constant.
        #[arg(long, value_enum)]
        format: Option<report::shader::Format>,
        /// The type of a source constant (glsl, hlsl, wgsl, rust).
        #[arg(long = "type", value_enum, default_value = "f32")]
        ty: BinaryArg,
        /// A lookup table for the integer exponents A..=B instead of one constant.
        #[arg(long, value_name = "A..=B", conflicts_with = "n")]
        table: Option<String>,
    },
    /// The error of common approximations of F(n) (e.g. (n+8)/(8π)) against the exact factor:
    /// largest over- and underestimate with the exponent where each occurs, and a table.
    #[command(
        after_help = "Examples:\n  brdfnorm approx blinn-phong-brdf\n  brdfnorm approx phong --json"
    )]
    Approx {
        /// The lobe.
        #[arg(value_parser = parse_lobe)]
        lobe: Lobe,
        /// Print one JSON document.
        #[arg(long)]
        json: bool,
    },
    /// Directional energy E(α) for light at polar angle α: the table E(α)/E(0) = F(n)·E(α) to D
    /// digits (two independent computations agreeing), a chart, or the check that the maximum
    /// is at α = 0.
    #[command(
        after_help = "Examples:\n  brdfnorm albedo blinn-phong-brdf --n 16\n  brdfnorm albedo phong --n 10 --angles 0,45,80 --digits 30 --json\n  brdfnorm albedo blinn-phong --n 64 --out albedo-out\n  brdfnorm albedo --check-max --n 0..=256"
    )]
    Albedo {
        /// The lobe (all four with --check-max when omitted).
        #[arg(value_parser = parse_lobe)]
        lobe: Option<Lobe>,
        /// The exponent (a number), or with --check-max a range A..=B (default 0..=256).
        #[arg(long, allow_hyphen_values = true)]
        n: Option<String>,
        /// Light angles in degrees, comma-separated, each in [0, 90).
        #[arg(long)]
        angles: Option<String>,
        /// Significant digits, correctly rounded (1..=60).
        #[arg(long, default_value_t = 20)]
        digits: u64,
        /// Print one JSON document.
        #[arg(long)]
        json: bool,
        /// Write DIR/albedo-<lobe>.svg: F(n)·E(α) for n ∈ {1, 4, 16, 64, 256} and the given n.
        #[arg(long)]
        out: Option<std::path::PathBuf>,
        /// Decide for every n in the range whether E(α) ≤ E(0) for all α.
        #[arg(long)]
        check_max: bool,
    },
    /// Generate the verified documentation site (Markdown with GitHub math): an index, and per
    /// lobe the checked derivation, F(n) exactly and to 20 digits, f32 constants and the
    /// approximation errors. Deterministic: regenerating reproduces it byte for byte.
    #[command(after_help = "Examples:\n  brdfnorm doc --out docs/site")]
    Doc {
        /// Output directory (created if missing; files it does not write are left alone).
        #[arg(long, default_value = "docs/site")]
        out: std::path::PathBuf,
        /// The committed bench data the speed charts are drawn from.
        #[arg(long, default_value = "docs/bench/points.json")]
        bench_data: std::path::PathBuf,
        /// markdown (GitHub math), html (static pages, math as MathML, no network needed) or
        /// latex (one standalone brdfnorm.tex with the lobe pages).
        #[arg(long, default_value = "markdown", value_parser = ["markdown", "html", "latex"])]
        format: String,
    },
    /// The stability map: every evaluation form of F(n) in f32 and f64, and the f64 quadrature
    /// rules and Monte Carlo, against the correctly rounded value over real n from −6 to 10⁷.
    #[command(
        after_help = "Examples:\n  brdfnorm stability\n  brdfnorm stability --lobe blinn-phong-brdf --out stab --json\n\nWrites DIR/stability.csv, DIR/stability.json, DIR/summary.txt and DIR/stability-<lobe>.svg."
    )]
    Stability {
        /// Lobe (repeatable). Default: all four.
        #[arg(long = "lobe", value_name = "LOBE", value_parser = parse_lobe)]
        lobes: Vec<Lobe>,
        /// Output directory.
        #[arg(long, default_value = "stability-out")]
        out: std::path::PathBuf,
        /// Print the summary as one JSON document instead of text.
        #[arg(long)]
        json: bool,
    },
}

/// f32 or f64 on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum BinaryArg {
    F32,
    F64,
}

impl From<BinaryArg> for brdfnorm::numeric::binary::Binary {
    fn from(b: BinaryArg) -> Self {
        match b {
            BinaryArg::F32 => Self::F32,
            BinaryArg::F64 => Self::F64,
        }
    }
}

fn parse_lobe(s: &str) -> Result<Lobe, String> {
    s.parse::<Lobe>().map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match run(cli) {
        Ok(code) => ExitCode::from(code),
        Err(e) => {
            eprintln!("brdfnorm: {e}");
            ExitCode::from(2)
        }
    }
}

fn run(cli: Cli) -> brdfnorm::Result<u8> {
    match cli.command {
        Command::Verify {
            lobes,
            n,
            digits,
            json,
        } => {
            let (start, end) = verify::parse_range(&n)?;
            let lobes = if lobes.is_empty() {
                Lobe::ALL.to_vec()
            } else {
                lobes
            };
            let cfg = verify::Config::new(lobes, start, end, digits)?;
            let bar = progress_bar(verify::exponents(&cfg) * cfg.lobes.len() as u64, json);
            let report = verify::run(&cfg, &|| bar.inc(1));
            bar.finish_and_clear();
            let out = if json {
                serde_json::to_string_pretty(&report).expect("report serializes") + "\n"
            } else {
                report::verify_text(&report)
            };
            print_out(&out);
            Ok(if report.passed() { 0 } else { 1 })
        }
        Command::Derive {
            lobe,
            format,
            n,
            exact,
        } => {
            let at = n
                .map(|s| s.parse::<Exponent>().and_then(|e| e.exact_integer()))
                .transpose()?;
            let range = verify::parse_range(&exact)?;
            if range.0.unsigned_abs().max(range.1.unsigned_abs()) > 10_000 {
                return Err(brdfnorm::Error::ExponentOutOfRange {
                    n: exact,
                    what: "derive --exact",
                    max: 10_000,
                });
            }
            let d = brdfnorm::derivation::builtin::derivation(lobe)
                .map_err(|e| brdfnorm::Error::BadRange(e.to_string()))?;
            let cfg = brdfnorm::derivation::check::CheckConfig {
                exact: range,
                ..Default::default()
            };
            let r = brdfnorm::derivation::check::check(&d, &cfg, at);
            let out = match format.as_str() {
                "json" => serde_json::to_string_pretty(&r).expect("report serializes") + "\n",
                "markdown" => report::derive_markdown(&r, range, at),
                "latex" => report::derive_latex(&r, range),
                _ => report::derive_text(&r, range, at),
            };
            print_out(&out);
            Ok(if r.holds { 0 } else { 1 })
        }
        Command::Check {
            files,
            n,
            digits,
            json,
            seed,
            require,
            domain,
        } => {
            use brdfnorm::derivation::check::Strength;
            let domain = match domain {
                Some(d) => Some(
                    brdfnorm::derivation::file::parse_domain(&d)
                        .map_err(|m| brdfnorm::Error::Parse(format!("--domain: {m}")))?,
                ),
                None => None,
            };
            let require = match require.as_str() {
                "symbolic" => Strength::Symbolic,
                "exact" => Strength::Exact,
                _ => Strength::Numeric,
            };
            let seed = seed.unwrap_or_else(rand::random::<u64>);
            let range = verify::parse_range(&n)?;
            if range.0.unsigned_abs().max(range.1.unsigned_abs()) > 20_000 {
                return Err(brdfnorm::Error::ExponentOutOfRange {
                    n,
                    what: "check --n",
                    max: 20_000,
                });
            }
            if digits == 0 || digits > 1000 {
                return Err(brdfnorm::Error::DigitsLimit {
                    digits,
                    what: "check",
                    max: 1000,
                });
            }
            let mut reports = Vec::new();
            let mut texts = Vec::new();
            for f in &files {
                let name = f.display().to_string();
                let bytes = std::fs::read(f)
                    .map_err(|e| brdfnorm::Error::Io(format!("cannot read {name}: {e}")))?;
                let kind = brdfnorm::derivation::document::Kind::of_path(&name);
                let parsed =
                    brdfnorm::derivation::file::parse_document(&bytes, kind, domain.clone())
                        .map_err(|e| brdfnorm::Error::Parse(render_parse_error(&name, &e)))?;
                let bar = spinner(format!("checking {name}"), json);
                let opt = brdfnorm::derivation::user::Options {
                    range,
                    digits,
                    seed,
                    require,
                };
                reports.push(brdfnorm::derivation::user::check_file_with(
                    &name, &parsed, &opt,
                ));
                bar.finish_and_clear();
                texts.push(String::from_utf8_lossy(&bytes).into_owned());
            }
            let ok = reports.iter().all(|r| r.holds);
            let out = if json {
                serde_json::to_string_pretty(&reports).expect("report serializes") + "\n"
            } else {
                reports
                    .iter()
                    .zip(&texts)
                    .map(|(r, t)| report::check_text(r, t))
                    .collect::<Vec<_>>()
                    .join("\n")
            };
            print_out(&out);
            Ok(if ok { 0 } else { 1 })
        }
        Command::Bench {
            lobes,
            n,
            digits,
            methods,
            out,
            repeats,
            json,
        } => {
            use brdfnorm::study::speed_accuracy::{self as sa, Method};
            let list = |s: &str, what: &str, max: u64| -> brdfnorm::Result<Vec<u64>> {
                s.split(',')
                    .map(|x| {
                        let v: u64 = x
                            .trim()
                            .parse()
                            .map_err(|_| brdfnorm::Error::BadRange(format!("{what} list '{s}'")))?;
                        if v > max {
                            return Err(brdfnorm::Error::ExponentOutOfRange {
                                n: v.to_string(),
                                what: "bench",
                                max,
                            });
                        }
                        Ok(v)
                    })
                    .collect()
            };
            let ns: Vec<i64> = list(&n, "exponent", 100_000)?
                .into_iter()
                .map(|v| v as i64)
                .collect();
            let ds = list(&digits, "digits", 10_000)?;
            if ds.contains(&0) {
                return Err(brdfnorm::Error::DigitsLimit {
                    digits: 0,
                    what: "bench",
                    max: 10_000,
                });
            }
            let methods: Vec<Method> = if methods.is_empty() {
                Method::ALL.to_vec()
            } else {
                methods
                    .iter()
                    .map(|m| m.parse())
                    .collect::<brdfnorm::Result<_>>()?
            };
            let lobes = if lobes.is_empty() {
                vec![Lobe::BlinnPhongBrdf]
            } else {
                lobes
            };
            brdfnorm::report::files::prepare_dir(&out)?;
            let cfg = sa::Config {
                lobes: lobes.clone(),
                ns: ns.clone(),
                digits: ds,
                methods,
                repeats: repeats.clamp(1, 100),
            };
            let bar = spinner("measuring".into(), json);
            let points = sa::run(&cfg, &|| bar.inc(1));
            bar.finish_and_clear();
            let write =
                |name: &str, data: &[u8]| brdfnorm::report::files::write_atomic(&out, name, data);
            let json_doc = serde_json::to_string_pretty(&points).expect("points serialize") + "\n";
            write("points.csv", sa::to_csv(&points).as_bytes())?;
            write("points.json", json_doc.as_bytes())?;
            let chart_err = |e: String| brdfnorm::Error::Io(e);
            for &lobe in &lobes {
                for &k in &ns {
                    let sel: Vec<_> = points
                        .iter()
                        .filter(|p| p.lobe == lobe && p.n == k)
                        .cloned()
                        .collect();
                    let svg = brdfnorm::report::chart::digits_vs_time(
                        &sel,
                        &format!("{lobe}, n = {k}: correct digits against time"),
                    )
                    .map_err(chart_err)?;
                    write(&format!("digits-vs-time-{lobe}-n{k}.svg"), svg.as_bytes())?;
                }
                let sel: Vec<_> = points.iter().filter(|p| p.lobe == lobe).cloned().collect();
                let svg = brdfnorm::report::chart::digits_vs_n(
                    &sel,
                    1e-3,
                    &format!(
                        "{lobe}: f64 rules and Monte Carlo, best digits within 1 ms, against n"
                    ),
                )
                .map_err(chart_err)?;
                write(&format!("digits-vs-n-{lobe}.svg"), svg.as_bytes())?;
            }
            let svg = brdfnorm::report::chart::claimed_vs_actual(
                &points,
                "claimed against actual digits (converged runs)",
            )
            .map_err(chart_err)?;
            write("claimed-vs-actual.svg", svg.as_bytes())?;
            if json {
                print_out(&json_doc);
            } else {
                print_out(&format!(
                    "{} points written to {} (points.csv, points.json, charts)\n",
                    points.len(),
                    out.display()
                ));
            }
            Ok(0)
        }
        Command::Albedo {
            lobe,
            n,
            angles,
            digits,
            json,
            out,
            check_max,
        } => {
            use brdfnorm::albedo::{self, maximum};
            if check_max {
                let (a, b) = verify::parse_range(n.as_deref().unwrap_or("0..=256"))?;
                if a < 0 || b > 4096 {
                    return Err(brdfnorm::Error::BadRange(format!(
                        "--check-max takes integer exponents in 0..=4096, not {a}..={b}"
                    )));
                }
                let lobes = lobe.map_or(Lobe::ALL.to_vec(), |l| vec![l]);
                let total = lobes.len() as u64 * (b - a + 1) as u64;
                let bar = progress_bar(total, json);
                let verdicts = maximum::check(&lobes, a as u32, b as u32, &|| bar.inc(1));
                bar.finish_and_clear();
                let verdicts = verdicts?;
                if json {
                    print_out(
                        &(serde_json::to_string_pretty(&verdicts).expect("serializes") + "\n"),
                    );
                } else {
                    print_out(&maximum::text(&verdicts));
                }
                return Ok(if verdicts.iter().all(|v| v.holds) {
                    0
                } else {
                    1
                });
            }
            let lobe = lobe.ok_or_else(|| {
                brdfnorm::Error::Unsupported("albedo needs a LOBE (or --check-max)".into())
            })?;
            let n_text = n.ok_or_else(|| {
                brdfnorm::Error::Unsupported("albedo needs --n N (or --check-max)".into())
            })?;
            let exponent: Exponent = n_text.parse()?;
            let angles: Vec<f64> = match angles {
                None => albedo::DEFAULT_ANGLES.to_vec(),
                Some(list) => list
                    .split(',')
                    .map(|x| {
                        x.trim()
                            .parse::<f64>()
                            .map_err(|_| brdfnorm::Error::BadRange(format!("angle list '{list}'")))
                    })
                    .collect::<brdfnorm::Result<_>>()?,
            };
            let bar = spinner("integrating".into(), json);
            let rows = albedo::table(lobe, exponent.value(), &angles, digits);
            bar.finish_and_clear();
            let rows = rows?;
            if let Some(dir) = out {
                brdfnorm::report::files::prepare_dir(&dir)?;
                let nf = exponent.value().to_f64();
                let mut ns = vec![1.0, 4.0, 16.0, 64.0, 256.0];
                if !ns.contains(&nf) {
                    ns.push(nf);
                }
                let curves: Vec<(f64, Vec<(f64, f64)>)> = ns
                    .iter()
                    .map(|&k| {
                        let pts = (0..180)
                            .map(|i| {
                                let a = f64::from(i) * 0.5;
                                albedo::ratio_fast(lobe, k, a).map(|r| (a, r))
                            })
                            .collect::<brdfnorm::Result<Vec<_>>>()?;
                        Ok((k, pts))
                    })
                    .collect::<brdfnorm::Result<_>>()?;
                let svg =
                    brdfnorm::report::chart::albedo(lobe, &curves).map_err(brdfnorm::Error::Io)?;
                brdfnorm::report::files::write_atomic(
                    &dir,
                    &format!("albedo-{lobe}.svg"),
                    svg.as_bytes(),
                )?;
            }
            if json {
                print_out(&(serde_json::to_string_pretty(&rows).expect("serializes") + "\n"));
            } else {
                let mut s = format!(
                    "{lobe}, n = {n_text}: directional energy E(α) and normalized albedo F(n)·E(α) = E(α)/E(0), {digits} digits\n{:>8}  {:>w$}  {:>w$}  {:>10}\n",
                    "α (°)",
                    "E(α)",
                    "F(n)·E(α)",
                    "agree",
                    w = digits as usize + 6
                );
                for r in &rows {
                    s.push_str(&format!(
                        "{:>8}  {:>w$}  {:>w$}  {:>10.1}\n",
                        r.alpha_deg,
                        r.energy,
                        r.albedo,
                        r.agreement_digits,
                        w = digits as usize + 6
                    ));
                }
                s.push_str("agree: decimal digits to which the two independent computations agree at the final precision\n");
                print_out(&s);
            }
            Ok(0)
        }
        Command::Doc {
            out,
            bench_data,
            format,
        } => {
            let json = std::fs::read_to_string(&bench_data).map_err(|e| {
                brdfnorm::Error::Io(format!("cannot read {}: {e}", bench_data.display()))
            })?;
            let bar = spinner("generating the site".into(), false);
            let pages = match format.as_str() {
                "html" => brdfnorm::report::site::html_site(&json),
                "latex" => brdfnorm::report::site::latex_document(),
                _ => brdfnorm::report::site::markdown_site(&json),
            };
            bar.finish_and_clear();
            let pages = pages?;
            brdfnorm::report::site::write(&out, &pages)?;
            print_out(&format!(
                "wrote {} pages under {}\n",
                pages.len(),
                out.display()
            ));
            Ok(0)
        }
        Command::Approx { lobe, json } => {
            use brdfnorm::study::approximations as ap;
            let analyses: Vec<ap::Analysis> = ap::for_lobe(lobe)
                .iter()
                .map(ap::analyze)
                .collect::<brdfnorm::Result<_>>()?;
            if json {
                print_out(&(serde_json::to_string_pretty(&analyses).expect("serializes") + "\n"));
            } else {
                print_out(&ap::text(&analyses));
            }
            Ok(0)
        }
        Command::Stability { lobes, out, json } => {
            use brdfnorm::study::stability as st;
            let lobes = if lobes.is_empty() {
                Lobe::ALL.to_vec()
            } else {
                lobes
            };
            brdfnorm::report::files::prepare_dir(&out)?;
            let total: usize = lobes.iter().map(|&l| st::exponents(l).len()).sum();
            let bar = progress_bar(total as u64, json);
            bar.set_message("mapping");
            let samples = st::run(&lobes, &|| bar.inc(1));
            bar.finish_and_clear();
            let rows = st::summarize(&samples);
            let text = st::summary_text(&rows);
            let write =
                |name: &str, data: &[u8]| brdfnorm::report::files::write_atomic(&out, name, data);
            write("stability.csv", st::to_csv(&samples).as_bytes())?;
            let doc = serde_json::json!({ "summary": rows, "samples": samples });
            write(
                "stability.json",
                (serde_json::to_string(&doc).expect("serializes") + "\n").as_bytes(),
            )?;
            write("summary.txt", text.as_bytes())?;
            for &lobe in &lobes {
                let svg = brdfnorm::report::chart::stability(&samples, lobe)
                    .map_err(brdfnorm::Error::Io)?;
                write(&format!("stability-{lobe}.svg"), svg.as_bytes())?;
            }
            if json {
                print_out(&(serde_json::to_string_pretty(&rows).expect("serializes") + "\n"));
            } else {
                print_out(&text);
            }
            Ok(0)
        }
        Command::Factor {
            lobe,
            n,
            digits,
            exact,
            energy,
            format,
            ty,
            table,
        } => {
            use brdfnorm::report::shader;
            let ty = ty.into();
            if let Some(range) = table {
                let (a, b) = verify::parse_range(&range)?;
                let format = format.unwrap_or(shader::Format::F32);
                let bar = spinner(format!("rounding {} constants", b - a + 1), false);
                let rows = shader::constants(lobe, a, b);
                bar.finish_and_clear();
                print_out(&shader::table(format, ty, lobe, a, &rows?)?);
                return Ok(0);
            }
            let n_text = n.unwrap_or_default();
            let n: Exponent = n_text.parse()?;
            if let Some(format) = format {
                let c = shader::constant_for(lobe, &n_text, &n)?;
                print_out(&shader::constant(format, ty, &c)?);
                return Ok(0);
            }
            let quantity = if energy {
                Quantity::Energy
            } else {
                Quantity::Factor
            };
            let line = if exact {
                let k = n.exact_integer()?;
                let e = closed::energy::<rug::Rational>(lobe, k)?;
                if energy {
                    e.to_string()
                } else {
                    e.factor().to_string()
                }
            } else {
                let bar = spinner(format!("computing {digits} digits"), digits < 100_000);
                let d = brdfnorm::digits(lobe, quantity, &n, digits);
                bar.finish_and_clear();
                d?.to_string()
            };
            print_out(&(line + "\n"));
            Ok(0)
        }
    }
}

/// `file:line:col: error: message`, the line, and a caret under the offending character.
fn render_parse_error(name: &str, e: &brdfnorm::derivation::file::FileError) -> String {
    if e.line == 0 {
        return format!("{name}: {}", e.message);
    }
    let mut s = format!("{name}:{}:{}: {}", e.line, e.column, e.message);
    if !e.text.is_empty() && e.column > 0 {
        let w = e.line.to_string().len();
        s.push_str(&format!(
            "\n{:w$} |\n{} | {}\n{:w$} | {}^",
            "",
            e.line,
            e.text,
            "",
            " ".repeat(e.column - 1)
        ));
    }
    s
}

fn print_out(s: &str) {
    let mut out = std::io::stdout().lock();
    // A closed pipe (e.g. `| head`) is not an error worth a panic.
    let _ = out.write_all(s.as_bytes()).and_then(|()| out.flush());
}

/// A spinner on a terminal for work of unknown length; nothing when piped or `quiet`.
fn spinner(msg: String, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new_spinner();
    bar.set_message(msg);
    bar.enable_steady_tick(std::time::Duration::from_millis(120));
    bar
}

/// A progress bar on a terminal, nothing when piped or with --json.
fn progress_bar(len: u64, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} verifying [{bar:40}] {pos}/{len} exponents ({eta})",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar
}
