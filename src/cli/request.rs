//! The one validation step between clap and the library (ripgrep's low-level/high-level
//! arguments): clap reads each flag into a typed value, and [`Request::from_command`] checks
//! what one flag alone cannot say — which flags combine, which form of `--n` a mode takes, the
//! ranges' bounds, an output place — before any work starts. Every command then receives a
//! request whose values are valid, so nothing after this file re-validates or `expect`s.

use std::path::PathBuf;

use brdfnorm::albedo::{self, compensation};
use brdfnorm::derivation::{check, document, domain, user};
use brdfnorm::lobe::{self, Exponent, Lobe, Quantity, checked_range};
use brdfnorm::report::{self, shader};
use brdfnorm::study::{approximations, speed_accuracy};
use brdfnorm::verify;
use rug::Rational;

use super::args::{CheckFormat, Command, DeriveFormat, DocFormat, ExponentOrRange, Range};

/// What the command line asked for that no single flag's parser can refuse (exit 2).
#[derive(Debug, thiserror::Error)]
pub enum UsageError {
    /// A range with real ends where the command steps through integers.
    #[error("{what} takes an integer range A..=B (or one exponent), not {range}")]
    RealRangeNotAllowed {
        /// The command and flag.
        what: &'static str,
        /// The range as given.
        range: String,
    },
    /// A range where the command takes one exponent.
    #[error("{what} takes one exponent, not the range {range}")]
    RangeNotAllowed {
        /// The command and flag.
        what: &'static str,
        /// The range as given.
        range: String,
    },
    /// `albedo --table --angles` that is not one sample count.
    #[error("albedo --table --angles takes one sample count K from 1 to {max}, not {given}")]
    TableSamples {
        /// What was given.
        given: String,
        /// The limit.
        max: usize,
    },
    /// A binary format with no file to write it to.
    #[error("{format} is binary: give --out FILE")]
    BinaryToTerminal {
        /// The format.
        format: &'static str,
    },
    /// A flag the mode does not use, or a mode's missing flag (clap's groups cover the rest).
    #[error("{0}")]
    Missing(&'static str),
    /// A value the library refuses before any work (a range's bounds, digits, an exponent).
    #[error(transparent)]
    Lobe(#[from] lobe::Error),
    /// `albedo`'s own bounds (the --check-max range).
    #[error(transparent)]
    Albedo(#[from] albedo::Error),
    /// An output place or a target the report layer refuses.
    #[error(transparent)]
    Report(#[from] report::Error),
    /// A `--domain` that cannot be read.
    #[error("--domain: {0}")]
    Domain(#[from] domain::DomainError),
}

/// `verify`.
pub struct Verify {
    /// Lobes, range and digits, validated by the library's constructor.
    pub config: verify::Config,
    /// One JSON document, no progress.
    pub json: bool,
}

/// `derive LOBE`.
pub struct Derive {
    /// The lobe.
    pub lobe: Lobe,
    /// Output format.
    pub format: DeriveFormat,
    /// Each step's exact value at this integer n.
    pub at: Option<i64>,
    /// The exact check's integer range, within [`check::MAX_EXACT_N`].
    pub exact: (i64, i64),
    /// Where to write the certificate, checked writable before any work.
    pub certificate: Option<PathBuf>,
}

/// `certify FILE...`.
pub struct Certify {
    /// The certificates.
    pub inputs: Vec<Input>,
    /// One JSON document.
    pub json: bool,
}

/// One input of `check`: a path, or standard input for `-`.
pub enum Input {
    /// A file.
    Path(PathBuf),
    /// Standard input.
    Stdin,
}

impl Input {
    /// A command-line file argument: `-` is standard input.
    pub fn from_arg(f: PathBuf) -> Input {
        if f.as_os_str() == "-" {
            Input::Stdin
        } else {
            Input::Path(f)
        }
    }

    /// The name a report gives the input.
    pub fn name(&self) -> String {
        match self {
            Input::Path(p) => p.display().to_string(),
            Input::Stdin => "<stdin>".into(),
        }
    }

    /// The input's bytes.
    ///
    /// # Errors
    /// The I/O error of reading it.
    pub fn read(&self) -> std::io::Result<Vec<u8>> {
        match self {
            Input::Stdin => {
                let mut b = Vec::new();
                std::io::Read::read_to_end(&mut std::io::stdin(), &mut b).map(|_| b)
            }
            Input::Path(p) => std::fs::read(p),
        }
    }
}

/// `check FILE…`.
pub struct Check {
    /// The inputs, in order.
    pub inputs: Vec<Input>,
    /// A kind that overrides every file's extension.
    pub kind: Option<document::Kind>,
    /// A domain that overrides every chain's.
    pub domain: Option<domain::Domain>,
    /// Range, digits, seed, strength, time limit.
    pub options: user::Options,
    /// Pass on what could be read.
    pub skip_unreadable: bool,
    /// One JSON document, no progress.
    pub json: bool,
    /// Where to write each file's certificate, checked writable before any work.
    pub certificates: Option<PathBuf>,
}

/// `bench`.
pub struct Bench {
    /// Lobes, exponents, digit targets, methods, repeats.
    pub config: speed_accuracy::Config,
    /// The output directory.
    pub out: PathBuf,
    /// One JSON document, no progress.
    pub json: bool,
}

/// `albedo --prove-max`.
pub struct AlbedoPeak {
    /// The lobes.
    pub lobes: Vec<Lobe>,
    /// The range of n, ends included.
    pub range: (Rational, Rational),
    /// The interval route's smallest angle, degrees.
    pub from_deg: Rational,
    /// Where to write the certificates, checked writable before any work.
    pub certificate: Option<PathBuf>,
    /// Where to write the margin charts.
    pub out: Option<PathBuf>,
    /// One JSON document, no progress.
    pub json: bool,
}

/// `albedo --check-certificate`.
pub struct AlbedoCheck {
    /// The certificate file.
    pub path: PathBuf,
    /// One JSON document.
    pub json: bool,
}

/// `albedo --check-max`.
pub struct AlbedoMax {
    /// The lobes.
    pub lobes: Vec<Lobe>,
    /// The exponents of the sweep, exact.
    pub ns: Vec<Rational>,
    /// One JSON document, no progress.
    pub json: bool,
}

/// `albedo LOBE --table`.
pub struct AlbedoTable {
    /// The lobe.
    pub lobe: Lobe,
    /// Each row's exponent, exact, with its name as typed.
    pub ns: Vec<(Rational, String)>,
    /// Samples of cos α per row.
    pub samples: usize,
    /// 1/E(α) or E(α)/E(0).
    pub quantity: compensation::Quantity,
    /// The table's format.
    pub format: report::compensation::Format,
    /// The file (stdout when none; a binary format always has one).
    pub out: Option<PathBuf>,
    /// No progress.
    pub json: bool,
}

/// `albedo LOBE --n N`.
pub struct Albedo {
    /// The lobe.
    pub lobe: Lobe,
    /// The exponent.
    pub n: Exponent,
    /// Light angles, degrees.
    pub angles: Vec<f64>,
    /// Significant digits.
    pub digits: u64,
    /// One route, or both cross-checked.
    pub route: albedo::Route,
    /// Where to write the chart.
    pub chart: Option<PathBuf>,
    /// One JSON document, no progress.
    pub json: bool,
}

/// `doc`.
pub struct Doc {
    /// The output directory.
    pub out: PathBuf,
    /// Bench data to chart instead of the built-in run.
    pub bench_data: Option<PathBuf>,
    /// The pages' format.
    pub format: DocFormat,
}

/// `approx LOBE`.
pub struct Approx {
    /// The lobe.
    pub lobe: Lobe,
    /// The exponents to tabulate the errors at; none for the whole analysis.
    pub at: Option<Vec<Exponent>>,
    /// One JSON document.
    pub json: bool,
}

/// `stability`.
pub struct Stability {
    /// The lobes.
    pub lobes: Vec<Lobe>,
    /// The output directory, checked before the sweep.
    pub out: PathBuf,
    /// One JSON document, no progress.
    pub json: bool,
}

/// `factor LOBE --table A..=B --format F`.
pub struct FactorTable {
    /// The lobe.
    pub lobe: Lobe,
    /// Format and precision.
    pub target: shader::Target,
    /// The integer range (bounded by `constants::table`, the one place that knows the limit).
    pub range: (i64, i64),
    /// The array's name.
    pub name: Option<String>,
}

/// `factor LOBE --n N --format F`.
pub struct FactorConstant {
    /// The lobe.
    pub lobe: Lobe,
    /// Format and precision.
    pub target: shader::Target,
    /// The exponent.
    pub n: Exponent,
    /// The constant's name.
    pub name: Option<String>,
}

/// `factor LOBE --n N` (digits, the exact form, or both; text or JSON).
pub struct Factor {
    /// The lobe.
    pub lobe: Lobe,
    /// The exponent (an integer when `exact`).
    pub n: Exponent,
    /// F(n) or E(n).
    pub quantity: Quantity,
    /// Print the exact form.
    pub exact: bool,
    /// Digits asked for (None: 50, printed only without `exact`).
    pub digits: Option<u64>,
    /// One JSON document.
    pub json: bool,
}

/// A command line, validated.
pub enum Request {
    /// `verify`.
    Verify(Verify),
    /// `derive`.
    Derive(Derive),
    /// `check`.
    Check(Check),
    /// `certify`.
    Certify(Certify),
    /// `bench`.
    Bench(Bench),
    /// `albedo --check-max`.
    AlbedoMax(AlbedoMax),
    /// `albedo --prove-max`.
    AlbedoPeak(AlbedoPeak),
    /// `albedo --check-certificate`.
    AlbedoCheck(AlbedoCheck),
    /// `albedo --table`.
    AlbedoTable(AlbedoTable),
    /// `albedo LOBE --n N`.
    Albedo(Albedo),
    /// `doc`.
    Doc(Doc),
    /// `approx`.
    Approx(Approx),
    /// `stability`.
    Stability(Stability),
    /// `factor --table`.
    FactorTable(FactorTable),
    /// `factor --format`.
    FactorConstant(FactorConstant),
    /// `factor`.
    Factor(Factor),
    /// `completions`.
    Completions(clap_complete::Shell),
    /// `man`, to stdout or as pages in a directory.
    Man(Option<PathBuf>),
}

impl Request {
    /// Validates what clap parsed.
    ///
    /// # Errors
    /// A [`UsageError`] naming the flag and what it takes.
    pub fn from_command(command: Command) -> Result<Request, UsageError> {
        Ok(match command {
            Command::Verify {
                lobes,
                n,
                digits,
                json,
            } => Request::Verify(Verify {
                config: verify::Config::new(lobes.or(&Lobe::ALL), n.0, n.1, digits)?,
                json: json.json,
            }),
            Command::Derive {
                lobe,
                format,
                n,
                exact,
                certificate,
            } => Request::Derive(Derive {
                certificate: match certificate {
                    Some(p) => {
                        report::files::check_output_path(&p)?;
                        Some(p)
                    }
                    None => None,
                },
                lobe: lobe.into(),
                format,
                at: n.map(|e| e.exact_integer()).transpose()?,
                exact: checked_range(
                    exact.0,
                    exact.1,
                    check::MAX_EXACT_N,
                    u64::MAX,
                    "derive --exact",
                )?,
            }),
            Command::Certify { files, json } => Request::Certify(Certify {
                inputs: files.into_iter().map(Input::from_arg).collect(),
                json: json.json,
            }),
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
                certificate,
            } => Request::Check(Check {
                certificates: match certificate {
                    Some(d) => {
                        report::files::check_output_dir(&d)?;
                        Some(d)
                    }
                    None => None,
                },
                inputs: files.into_iter().map(Input::from_arg).collect(),
                kind: format.map(|f| match f {
                    CheckFormat::Deriv => document::Kind::Deriv,
                    CheckFormat::Tex => document::Kind::Tex,
                    CheckFormat::Md => document::Kind::Markdown,
                    CheckFormat::Ipynb => document::Kind::Notebook,
                }),
                domain: domain.map(|d| domain::parse_domain(&d)).transpose()?,
                options: user::Options {
                    range: checked_range(n.0, n.1, user::MAX_RANGE_N, u64::MAX, "check --n")?,
                    digits,
                    seed: seed.unwrap_or_else(rand::random::<u64>),
                    require: require.into(),
                    time_limit: std::time::Duration::from_secs_f64(time_limit),
                },
                skip_unreadable,
                json: json.json,
            }),
            Command::Bench {
                lobes,
                n,
                digits,
                methods,
                out,
                repeats,
                json,
            } => {
                report::files::check_output_dir(&out)?;
                Request::Bench(Bench {
                    config: speed_accuracy::Config {
                        lobes: if lobes.is_empty() {
                            vec![Lobe::BlinnPhongBrdf]
                        } else {
                            lobes.into_iter().map(Lobe::from).collect()
                        },
                        ns: n,
                        digits,
                        methods: if methods.is_empty() {
                            speed_accuracy::Method::ALL.to_vec()
                        } else {
                            methods
                        },
                        repeats,
                    },
                    out,
                    json: json.json,
                })
            }
            Command::Albedo {
                lobe,
                n,
                angles,
                digits,
                json,
                out,
                check_max,
                prove_max,
                from_deg,
                certificate,
                check_certificate,
                step,
                cross_check,
                table,
                ratio,
                format,
            } => {
                let json = json.json;
                if check_max {
                    return albedo_max(lobe.map(Lobe::from), n, step, json);
                }
                if prove_max {
                    return albedo_peak(lobe.map(Lobe::from), n, from_deg, certificate, out, json);
                }
                if let Some(path) = check_certificate {
                    return Ok(Request::AlbedoCheck(AlbedoCheck { path, json }));
                }
                let (Some(lobe), Some(n)) = (lobe, n) else {
                    return Err(UsageError::Missing(
                        "albedo takes LOBE and --n unless --check-max is given",
                    ));
                };
                let lobe = Lobe::from(lobe);
                if table {
                    return albedo_table(lobe, n, &angles, ratio, format, out, json);
                }
                let n = match n {
                    ExponentOrRange::One(e) => e,
                    other => {
                        return Err(UsageError::RangeNotAllowed {
                            what: if matches!(other, ExponentOrRange::List(_)) {
                                "albedo --n (without --table)"
                            } else {
                                "albedo --n (without --check-max)"
                            },
                            range: other.to_string(),
                        });
                    }
                };
                if let Some(dir) = &out {
                    report::files::check_output_dir(dir)?;
                }
                Request::Albedo(Albedo {
                    lobe,
                    n,
                    angles: if angles.is_empty() {
                        albedo::DEFAULT_ANGLES.to_vec()
                    } else {
                        angles
                    },
                    digits,
                    route: if cross_check {
                        albedo::Route::CrossCheck
                    } else {
                        albedo::Route::Default
                    },
                    chart: out,
                    json,
                })
            }
            Command::Doc {
                out,
                bench_data,
                format,
            } => {
                report::files::check_output_dir(&out)?;
                Request::Doc(Doc {
                    out,
                    bench_data,
                    format,
                })
            }
            Command::Approx { lobe, n, json } => Request::Approx(Approx {
                lobe: lobe.into(),
                at: n.map(approx_exponents).transpose()?,
                json: json.json,
            }),
            Command::Stability { lobes, out, json } => {
                report::files::check_output_dir(&out)?;
                Request::Stability(Stability {
                    lobes: lobes.or(&Lobe::ALL),
                    out,
                    json: json.json,
                })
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
                let target = |f| shader::Target::new(f, ty.into());
                match (table, n) {
                    (Some(Range(a, b)), _) => Request::FactorTable(FactorTable {
                        lobe,
                        target: target(format.unwrap_or(shader::Format::F32))?,
                        range: (a, b),
                        name,
                    }),
                    (None, None) => {
                        return Err(UsageError::Missing("factor takes --n N or --table A..=B"));
                    }
                    (None, Some(n)) => match format {
                        Some(f) => Request::FactorConstant(FactorConstant {
                            lobe,
                            target: target(f)?,
                            n,
                            name,
                        }),
                        None => {
                            if exact {
                                n.exact_integer()?;
                            }
                            Request::Factor(Factor {
                                lobe,
                                n,
                                quantity: if energy {
                                    Quantity::Energy
                                } else {
                                    Quantity::Factor
                                },
                                exact,
                                digits,
                                json,
                            })
                        }
                    },
                }
            }
            Command::Completions { shell } => Request::Completions(shell.into()),
            Command::Man { out } => {
                if let Some(dir) = &out {
                    report::files::check_output_dir(dir)?;
                }
                Request::Man(out)
            }
        })
    }
}

/// `--n` of `albedo --check-max` and `--prove-max`: a range with real ends, one exponent (a range
/// of one), or `default` when absent; a list is refused, naming `what`.
fn real_range(
    n: Option<ExponentOrRange>,
    default: (i64, i64),
    what: &'static str,
) -> Result<(Rational, Rational), UsageError> {
    Ok(match n {
        None => (default.0.into(), default.1.into()),
        Some(ExponentOrRange::Range(r)) => (r.0.into(), r.1.into()),
        Some(ExponentOrRange::RealRange(a, b)) => (a.value().clone(), b.value().clone()),
        Some(ExponentOrRange::One(e)) => (e.value().clone(), e.value().clone()),
        Some(list @ ExponentOrRange::List(_)) => {
            return Err(UsageError::RangeNotAllowed {
                what,
                range: list.to_string(),
            });
        }
    })
}

/// `albedo --check-max`: a range A..=B with real ends (default 0..=256) or one exponent,
/// stepped by `--step` (default 1).
fn albedo_max(
    lobe: Option<Lobe>,
    n: Option<ExponentOrRange>,
    step: Option<Exponent>,
    json: bool,
) -> Result<Request, UsageError> {
    let (a, b) = real_range(
        n,
        (0, 256),
        "albedo --check-max --n (a range A..=B with --step)",
    )?;
    let step = step.map_or_else(|| Rational::from(1), |s| s.value().clone());
    Ok(Request::AlbedoMax(AlbedoMax {
        lobes: lobe.map_or(Lobe::ALL.to_vec(), |l| vec![l]),
        ns: albedo::maximum::exponents(&a, &b, &step)?,
        json,
    }))
}

/// `albedo --prove-max`: the lobes and the range of n.
fn albedo_peak(
    lobe: Option<Lobe>,
    n: Option<ExponentOrRange>,
    from_deg: Option<String>,
    certificate: Option<PathBuf>,
    out: Option<PathBuf>,
    json: bool,
) -> Result<Request, UsageError> {
    let (a, b) = real_range(n, (-4, 1024), "albedo --prove-max --n (a range A..=B)")?;
    if a > b || b > 4096 {
        return Err(UsageError::RangeNotAllowed {
            what: "albedo --prove-max --n (A ≤ B ≤ 4096)",
            range: format!("{a}..={b}"),
        });
    }
    let from_deg = match from_deg {
        None => Rational::from(5),
        Some(d) => match d.parse::<Exponent>() {
            Ok(e) => e.value().clone(),
            Err(_) => {
                return Err(UsageError::RangeNotAllowed {
                    what: "albedo --prove-max --from-deg (an angle in degrees)",
                    range: d,
                });
            }
        },
    };
    if from_deg <= 0 || from_deg >= 90 {
        return Err(UsageError::RangeNotAllowed {
            what: "albedo --prove-max --from-deg (an angle strictly between 0 and 90)",
            range: from_deg.to_string(),
        });
    }
    if let Some(p) = &certificate {
        report::files::check_output_path(p)?;
    }
    Ok(Request::AlbedoPeak(AlbedoPeak {
        lobes: lobe.map_or(Lobe::ALL.to_vec(), |l| vec![l]),
        range: (a, b),
        from_deg,
        certificate,
        out,
        json,
    }))
}

/// `albedo LOBE --table`: the exponents (a list, one, or an integer range), K from `--angles`.
fn albedo_table(
    lobe: Lobe,
    n: ExponentOrRange,
    angles: &[f64],
    ratio: bool,
    format: report::compensation::Format,
    out: Option<PathBuf>,
    json: bool,
) -> Result<Request, UsageError> {
    use compensation::MAX_SAMPLES;
    let ns: Vec<(Rational, String)> = match n {
        ExponentOrRange::One(e) => vec![(e.value().clone(), e.to_string())],
        ExponentOrRange::List(l) => l
            .iter()
            .map(|e| (e.value().clone(), e.to_string()))
            .collect(),
        ExponentOrRange::Range(r) => {
            let (a, b) = checked_range(
                r.0,
                r.1,
                lobe::MAX_EXACT_N,
                MAX_SAMPLES as u64,
                "albedo --table --n",
            )?;
            (a..=b)
                .map(|k| (Rational::from(k), k.to_string()))
                .collect()
        }
        real @ ExponentOrRange::RealRange(..) => {
            return Err(UsageError::RealRangeNotAllowed {
                what: "albedo --table --n",
                range: real.to_string(),
            });
        }
    };
    let samples = match angles {
        [k] if k.fract() == 0.0 && *k >= 1.0 && *k <= MAX_SAMPLES as f64 => *k as usize,
        [] => 64,
        _ => {
            return Err(UsageError::TableSamples {
                given: angles
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(","),
                max: MAX_SAMPLES,
            });
        }
    };
    match &out {
        None if !format.is_text() => return Err(UsageError::BinaryToTerminal { format: "exr" }),
        Some(path) => report::files::check_output_path(path)?,
        None => {}
    }
    Ok(Request::AlbedoTable(AlbedoTable {
        lobe,
        ns,
        samples,
        quantity: if ratio {
            compensation::Quantity::Ratio
        } else {
            compensation::Quantity::InverseEnergy
        },
        format,
        out,
        json,
    }))
}

/// `approx --n`: one exponent, a list, or the integers of a range of at most
/// [`approximations::MAX_EXPONENTS`].
fn approx_exponents(n: ExponentOrRange) -> Result<Vec<Exponent>, UsageError> {
    Ok(match n {
        ExponentOrRange::One(e) => vec![e],
        ExponentOrRange::List(l) => l,
        ExponentOrRange::Range(r) => {
            let (a, b) = checked_range(
                r.0,
                r.1,
                lobe::MAX_EXACT_N,
                approximations::MAX_EXPONENTS,
                "approx --n",
            )?;
            (a..=b).map(Exponent::from_integer).collect()
        }
        real @ ExponentOrRange::RealRange(..) => {
            return Err(UsageError::RealRangeNotAllowed {
                what: "approx --n",
                range: real.to_string(),
            });
        }
    })
}
