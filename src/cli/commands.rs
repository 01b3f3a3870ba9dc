//! Each command: call the library, hand the result to `report`, say the exit code. The limits,
//! the sampling and the rendering live in the library; what is here is which call each flag
//! makes and where the output goes.

use brdfnorm::derivation::{builtin, check, document, domain, file, user};
use brdfnorm::lobe::{Exponent, Lobe, Quantity, checked_range, closed, constants};
use brdfnorm::report::{self, bundle, shader, site, studies};
use brdfnorm::study::{approximations, speed_accuracy, stability};
use brdfnorm::{Error, Result, albedo, verify};
use clap::CommandFactory;
use rug::Rational;

use super::args::{CheckFormat, Cli, Command, DeriveFormat, DocFormat, ExponentOrRange, Range};
use super::progress::{bar, spinner};

/// Runs one command; the exit code of a command that ran (0, or 1 for a failed check).
pub fn run(command: Command) -> Result<u8> {
    match command {
        Command::Verify {
            lobes,
            n,
            digits,
            json,
        } => {
            let cfg = verify::Config::new(lobes.or(&Lobe::ALL), n.0, n.1, digits)?;
            let total = verify::exponents(&cfg) * cfg.lobes.len() as u64;
            let progress = bar(total, "verifying", json.json);
            let r = verify::run(&cfg, &|| progress.inc(1));
            progress.finish_and_clear();
            print_out(&if json.json {
                report::json_pretty(&r)
            } else {
                report::verify_text(&r)
            })?;
            Ok(u8::from(!r.passed()))
        }
        Command::Derive {
            lobe,
            format,
            n,
            exact,
        } => {
            let lobe = Lobe::from(lobe);
            let at = n.map(|e| e.exact_integer()).transpose()?;
            let range = checked_range(
                exact.0,
                exact.1,
                check::MAX_EXACT_N,
                u64::MAX,
                "derive --exact",
            )?;
            let d = builtin::derivation(lobe)?;
            let cfg = check::CheckConfig {
                exact: range,
                ..Default::default()
            };
            let r = check::check(&d, &cfg, at);
            print_out(&match format {
                DeriveFormat::Json => report::json_pretty(&r),
                DeriveFormat::Markdown => report::derive_markdown(&r, range, at),
                DeriveFormat::Latex => report::derive_latex(&r, range, at),
                DeriveFormat::Text => report::derive_text(&r, range, at),
            })?;
            Ok(u8::from(!r.holds))
        }
        Command::Check {
            files,
            format,
            skip_unreadable,
            time_limit,
            n,
            digits,
            json,
            seed,
            require,
            domain,
        } => {
            let domain = domain.map(|d| domain::parse_domain(&d)).transpose()?;
            let opt = user::Options {
                range: checked_range(n.0, n.1, user::MAX_RANGE_N, u64::MAX, "check --n")?,
                digits,
                seed: seed.unwrap_or_else(rand::random::<u64>),
                require: require.into(),
                time_limit: std::time::Duration::from_secs_f64(time_limit),
            };
            let forced = format.map(|f| match f {
                CheckFormat::Deriv => document::Kind::Deriv,
                CheckFormat::Tex => document::Kind::Tex,
                CheckFormat::Md => document::Kind::Markdown,
                CheckFormat::Ipynb => document::Kind::Notebook,
            });
            let mut reports = Vec::new();
            let mut texts = Vec::new();
            let mut unreadable = false;
            for f in &files {
                let stdin = f.as_os_str() == "-";
                let path = if stdin {
                    "<stdin>".to_string()
                } else {
                    f.display().to_string()
                };
                let bytes = if stdin {
                    let mut b = Vec::new();
                    std::io::Read::read_to_end(&mut std::io::stdin(), &mut b).map(|_| b)
                } else {
                    std::fs::read(f)
                };
                let kind = forced.unwrap_or_else(|| document::Kind::of_path(&path));
                let parsed = bytes
                    .map_err(|e| format!("cannot read {path}: {e}"))
                    .and_then(|b| {
                        file::parse_document(&b, kind, domain.clone())
                            .map(|p| (p, String::from_utf8_lossy(&b).into_owned()))
                            .map_err(|e| report::document_error_text(&path, &e))
                    });
                match parsed {
                    Ok((parsed, text)) => {
                        let progress = spinner(format!("checking {path}"), json.json);
                        reports.push(user::check_file_with(&path, &parsed, &opt));
                        progress.finish_and_clear();
                        texts.push(text);
                    }
                    Err(e) => {
                        // One file that cannot be read stops no other: it is reported, and the
                        // run exits 2 at the end.
                        unreadable = true;
                        if !json.json {
                            eprintln!("brdfnorm: {e}");
                        }
                        reports.push(user::FileReport::unreadable(&path, e));
                        texts.push(String::new());
                    }
                }
            }
            print_out(&if json.json {
                report::json_pretty(&reports)
            } else {
                let parts: Vec<String> = reports
                    .iter()
                    .zip(&texts)
                    .filter(|(r, _)| r.error.is_none())
                    .map(|(r, t)| report::check_text(r, t, skip_unreadable))
                    .collect();
                parts.join("\n")
            })?;
            // A file none of whose math could be read was not read at all.
            let nothing_read = reports
                .iter()
                .any(|r| r.error.is_none() && r.lines.is_empty() && !r.unread.is_empty());
            if unreadable || nothing_read {
                return Ok(2);
            }
            Ok(u8::from(!reports.iter().all(|r| r.passes(skip_unreadable))))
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
            let methods = if methods.is_empty() {
                speed_accuracy::Method::ALL.to_vec()
            } else {
                methods
            };
            let lobes = if lobes.is_empty() {
                vec![Lobe::BlinnPhongBrdf]
            } else {
                lobes.into_iter().map(Lobe::from).collect()
            };
            report::files::prepare_dir(&out)?;
            let cfg = speed_accuracy::Config {
                lobes,
                ns: n,
                digits,
                methods,
                repeats,
            };
            let progress = spinner("measuring".into(), json.json);
            let points = speed_accuracy::run(&cfg, &|| progress.inc(1));
            progress.finish_and_clear();
            bundle::write(&out, &bundle::bench(&points)?)?;
            print_out(&if json.json {
                report::json_pretty(&points)
            } else {
                format!(
                    "{} points written to {} (points.csv, points.json, charts)\n",
                    points.len(),
                    out.display()
                )
            })?;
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
            step,
            cross_check,
            table,
            ratio,
            format,
        } => {
            if check_max {
                let (a, b): (Rational, Rational) = match n {
                    None => (0.into(), 256.into()),
                    Some(ExponentOrRange::Range(r)) => (r.0.into(), r.1.into()),
                    Some(ExponentOrRange::RealRange(a, b)) => {
                        (a.value().clone(), b.value().clone())
                    }
                    Some(ExponentOrRange::One(e)) => (e.value().clone(), e.value().clone()),
                    Some(list @ ExponentOrRange::List(_)) => {
                        return Err(Error::RangeNotAllowed {
                            what: "albedo --check-max --n (a range A..=B with --step)",
                            range: list.to_string(),
                        });
                    }
                };
                let step = step.map_or_else(|| Rational::from(1), |s| s.value().clone());
                let ns = albedo::maximum::exponents(&a, &b, &step)?;
                let lobes = lobe.map_or(Lobe::ALL.to_vec(), |l| vec![l.into()]);
                let total = (lobes.len() * ns.len()) as u64;
                let progress = bar(total, "checking", json.json);
                let verdicts = albedo::maximum::check(&lobes, &ns, &|| progress.inc(1));
                progress.finish_and_clear();
                let verdicts = verdicts?;
                print_out(&if json.json {
                    report::json_pretty(&verdicts)
                } else {
                    studies::maximum_text(&verdicts)
                })?;
                return Ok(u8::from(!verdicts.iter().all(|v| v.holds)));
            }
            let lobe = Lobe::from(lobe.expect("clap requires LOBE without --check-max"));
            if table {
                return compensation_table(lobe, n, &angles, ratio, format, out.as_deref(), json);
            }
            let n = match n.expect("clap requires --n without --check-max") {
                ExponentOrRange::One(e) => e,
                other => {
                    let what = if matches!(other, ExponentOrRange::List(_)) {
                        "albedo --n (without --table)"
                    } else {
                        "albedo --n (without --check-max)"
                    };
                    return Err(Error::RangeNotAllowed {
                        what,
                        range: other.to_string(),
                    });
                }
            };
            let angles = if angles.is_empty() {
                albedo::DEFAULT_ANGLES.to_vec()
            } else {
                angles
            };
            let progress = spinner("integrating".into(), json.json);
            let route = if cross_check {
                albedo::Route::CrossCheck
            } else {
                albedo::Route::Default
            };
            let rows = albedo::table(lobe, n.value(), &angles, digits, route);
            progress.finish_and_clear();
            let rows = rows?;
            if let Some(dir) = out {
                let mut ns = albedo::CHART_EXPONENTS.to_vec();
                let nf = rug::Float::with_val(53, n.value()).to_f64();
                if !ns.contains(&nf) {
                    ns.push(nf);
                }
                bundle::write(
                    &dir,
                    &bundle::albedo(lobe, &albedo::curves(lobe, &ns, 0.5)?)?,
                )?;
            }
            print_out(&if json.json {
                report::json_pretty(&report::AlbedoDocument {
                    lobe,
                    n: report::JsonExponent::new(&n.to_string(), n.value()),
                    digits,
                    rows: &rows,
                })
            } else {
                studies::albedo_text(lobe, &n.to_string(), digits, &rows)
            })?;
            Ok(0)
        }
        Command::Doc {
            out,
            bench_data,
            format,
        } => {
            let json = match &bench_data {
                Some(path) => std::fs::read_to_string(path).map_err(|source| Error::Read {
                    path: path.clone(),
                    source,
                })?,
                None => site::BENCH_DATA.to_string(),
            };
            let progress = spinner("generating the site".into(), false);
            let pages = match format {
                DocFormat::Html => site::html_site(&json).map(site::files),
                DocFormat::Latex => site::latex_document(),
                DocFormat::Markdown => site::markdown_site(&json).map(site::files),
            };
            progress.finish_and_clear();
            let pages = pages?;
            bundle::write(&out, &pages)?;
            print_out(&format!(
                "wrote {} pages under {}\n",
                pages.len(),
                out.display()
            ))?;
            Ok(0)
        }
        Command::Approx { lobe, n, json } => {
            let lobe = Lobe::from(lobe);
            let Some(n) = n else {
                let analyses: Vec<approximations::Analysis> = approximations::for_lobe(lobe)
                    .iter()
                    .map(approximations::analyze)
                    .collect::<brdfnorm::study::Result<_>>()?;
                print_out(&if json.json {
                    report::json_pretty(&analyses)
                } else {
                    studies::approximations_text(&analyses)
                })?;
                return Ok(0);
            };
            let ns: Vec<Exponent> = match n {
                ExponentOrRange::One(e) => vec![e],
                ExponentOrRange::Range(r) => {
                    let (a, b) = checked_range(
                        r.0,
                        r.1,
                        brdfnorm::lobe::MAX_EXACT_N,
                        approximations::MAX_EXPONENTS,
                        "approx --n",
                    )?;
                    (a..=b).map(Exponent::from_integer).collect()
                }
                real @ ExponentOrRange::RealRange(..) => {
                    return Err(Error::RealRangeNotAllowed {
                        what: "approx --n",
                        range: real.to_string(),
                    });
                }
                ExponentOrRange::List(l) => l,
            };
            let rows = approximations::errors_at(lobe, &ns)?;
            print_out(&if json.json {
                report::json_pretty(&rows)
            } else {
                studies::errors_at_text(lobe, &rows)
            })?;
            Ok(0)
        }
        Command::Stability { lobes, out, json } => {
            let lobes = lobes.or(&Lobe::ALL);
            report::files::prepare_dir(&out)?;
            let total: usize = lobes.iter().map(|&l| stability::exponents(l).len()).sum();
            let progress = bar(total as u64, "mapping", json.json);
            let samples = stability::run(&lobes, &|| progress.inc(1));
            progress.finish_and_clear();
            let rows = stability::summarize(&samples);
            bundle::write(&out, &bundle::stability(&samples, &rows, &lobes)?)?;
            print_out(&if json.json {
                report::json_pretty(&rows)
            } else {
                studies::stability_text(&rows)
            })?;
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
            name,
            json,
        } => {
            let lobe = Lobe::from(lobe);
            let ty = ty.into();
            if let Some(Range(a, b)) = table {
                let format = format.unwrap_or(shader::Format::F32);
                let target = shader::Target::new(format, ty)?;
                // constants::table validates the range (the one place it is checked).
                let count = b.saturating_sub(a).saturating_add(1);
                let progress = spinner(format!("rounding {count} constants"), false);
                let rows = constants::table(lobe, a, b);
                progress.finish_and_clear();
                print_out(&shader::table_named(
                    target,
                    lobe,
                    a,
                    &rows?,
                    name.as_deref(),
                ))?;
                return Ok(0);
            }
            let n = n.expect("clap requires --n without --table");
            if let Some(format) = format {
                let target = shader::Target::new(format, ty)?;
                let c = constants::constant_for(lobe, &n.to_string(), &n)?;
                print_out(&shader::constant_named(target, &c, name.as_deref()))?;
                return Ok(0);
            }
            let exact_form = if exact {
                let e = closed::energy::<rug::Rational>(lobe, n.exact_integer()?)?;
                Some(if energy {
                    e.to_string()
                } else {
                    e.factor().to_string()
                })
            } else {
                None
            };
            // Digits unless only the exact form was asked for.
            let value = if exact_form.is_none() || digits.is_some() || json {
                let d = digits.unwrap_or(50);
                let quantity = if energy {
                    Quantity::Energy
                } else {
                    Quantity::Factor
                };
                let progress = spinner(format!("computing {d} digits"), d < 100_000 && !json);
                let v = brdfnorm::lobe::digits(lobe, quantity, &n, d);
                progress.finish_and_clear();
                Some((d, v?.to_string()))
            } else {
                None
            };
            if json {
                let (d, v) = value.expect("computed for --json");
                print_out(&report::json_pretty(&report::FactorValue {
                    lobe,
                    n: report::JsonExponent::new(&n.to_string(), n.value()),
                    quantity: if energy { "energy" } else { "factor" },
                    digits: d,
                    value: v,
                    exact: exact_form,
                }))?;
                return Ok(0);
            }
            let lines: Vec<String> = exact_form
                .into_iter()
                .chain(value.map(|(_, v)| v))
                .collect();
            print_out(&(lines.join("\n") + "\n"))?;
            Ok(0)
        }
        Command::Completions { shell } => {
            let mut buf = Vec::new();
            let shell: clap_complete::Shell = shell.into();
            clap_complete::generate(shell, &mut Cli::command(), "brdfnorm", &mut buf);
            print_out(&String::from_utf8_lossy(&buf))?;
            Ok(0)
        }
        Command::Man { out } => {
            let roff = |cmd: clap::Command| {
                let mut buf = Vec::new();
                clap_mangen::Man::new(cmd)
                    .render(&mut buf)
                    .expect("writing into memory cannot fail");
                buf
            };
            let Some(dir) = out else {
                print_out(&String::from_utf8_lossy(&roff(Cli::command())))?;
                return Ok(0);
            };
            // The page names the main page's SEE ALSO gives: brdfnorm-<command>(1).
            // Built, so that the generated `help` command is among the subcommands too.
            let mut main = Cli::command();
            main.build();
            let mut pages = vec![bundle::File {
                name: "brdfnorm.1".into(),
                bytes: roff(main.clone()),
            }];
            for sub in main.get_subcommands() {
                let name = format!("brdfnorm-{}", sub.get_name());
                // `help` lists the commands again as its own subcommands; its page says what it
                // does and refers to the commands' pages, not to brdfnorm-help-<command>(1).
                let cmd = if sub.get_name() == "help" {
                    clap::Command::new(name.clone())
                        .about(sub.get_about().cloned().unwrap_or_default())
                        .arg(
                            clap::Arg::new("command")
                                .value_name("COMMAND")
                                .num_args(0..)
                                .help("The command whose help to print (see brdfnorm(1))"),
                        )
                } else {
                    sub.clone().name(name.clone())
                };
                pages.push(bundle::File {
                    name: format!("{name}.1"),
                    bytes: roff(cmd),
                });
            }
            bundle::write(&dir, &pages)?;
            Ok(0)
        }
    }
}

/// `albedo LOBE --table`: the exponents (a list, one, or an integer range), K from `--angles`,
/// the table to stdout or, atomically, to `out`.
fn compensation_table(
    lobe: Lobe,
    n: Option<ExponentOrRange>,
    angles: &[f64],
    ratio: bool,
    format: report::compensation::Format,
    out: Option<&std::path::Path>,
    json: super::args::Json,
) -> Result<u8> {
    use albedo::compensation::{MAX_SAMPLES, Quantity};
    let ns: Vec<(Rational, String)> = match n.expect("clap requires --n with a lobe") {
        ExponentOrRange::One(e) => vec![(e.value().clone(), e.to_string())],
        ExponentOrRange::List(l) => l
            .iter()
            .map(|e| (e.value().clone(), e.to_string()))
            .collect(),
        ExponentOrRange::Range(r) => {
            let (a, b) = checked_range(
                r.0,
                r.1,
                brdfnorm::lobe::MAX_EXACT_N,
                MAX_SAMPLES as u64,
                "albedo --table --n",
            )?;
            (a..=b)
                .map(|k| (Rational::from(k), k.to_string()))
                .collect()
        }
        real @ ExponentOrRange::RealRange(..) => {
            return Err(Error::RealRangeNotAllowed {
                what: "albedo --table --n",
                range: real.to_string(),
            });
        }
    };
    let samples = match angles {
        [k] if k.fract() == 0.0 && *k >= 1.0 && *k <= MAX_SAMPLES as f64 => *k as usize,
        [] => 64,
        _ => {
            return Err(Error::TableSamples {
                given: angles
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(","),
                max: MAX_SAMPLES,
            });
        }
    };
    if !format.is_text() && out.is_none() {
        return Err(Error::BinaryToTerminal { format: "exr" });
    }
    if let Some(path) = out {
        report::files::check_output_path(path)?;
    }
    let quantity = if ratio {
        Quantity::Ratio
    } else {
        Quantity::InverseEnergy
    };
    let progress = bar(ns.len() as u64, "tabulating", json.json);
    let t = albedo::compensation::table(lobe, &ns, samples, quantity, &|| progress.inc(1));
    progress.finish_and_clear();
    let bytes = report::compensation::render(&t?, format)?;
    match out {
        Some(path) => {
            report::files::write_file(path, &bytes)?;
        }
        None => print_out(&String::from_utf8_lossy(&bytes))?,
    }
    Ok(0)
}

/// Writes to standard output: an error is reported, a closed pipe (`| head`) ends quietly.
fn print_out(s: &str) -> Result<(), report::Error> {
    report::files::write_stdout(s.as_bytes())
}
