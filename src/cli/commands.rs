//! Each command: call the library, hand the result to `report`, say the exit code. The values
//! arrive validated ([`super::request`]); the limits, the sampling and the rendering live in the
//! library; what is here is which call each request makes and where the output goes.

use brdfnorm::derivation::{builtin, check, file, user};
use brdfnorm::lobe::{Quantity, closed, constants};
use brdfnorm::report::{self, bundle, shader, site, studies};
use brdfnorm::study::{approximations, speed_accuracy, stability};
use brdfnorm::{Error, Result, albedo, verify};
use clap::CommandFactory;

use super::args::{Cli, DeriveFormat, DocFormat};
use super::progress::{bar, spinner};
use super::request::{self as req, Request};

/// Runs one request; the exit code of a command that ran (0, or 1 for a failed check; `check`
/// exits 2 when an input could not be read, after checking the others).
pub fn run(request: Request) -> Result<u8> {
    match request {
        Request::Verify(r) => verify(r),
        Request::Derive(r) => derive(r),
        Request::Check(r) => check_files(r),
        Request::Certify(r) => certify(r),
        Request::Bench(r) => bench(r),
        Request::AlbedoMax(r) => albedo_max(r),
        Request::AlbedoPeak(r) => albedo_peak(r),
        Request::AlbedoCheck(r) => albedo_check(r),
        Request::AlbedoTable(r) => albedo_table(r),
        Request::Albedo(r) => albedo(r),
        Request::Doc(r) => doc(r),
        Request::Approx(r) => approx(r),
        Request::Stability(r) => stability(r),
        Request::FactorTable(r) => factor_table(r),
        Request::FactorConstant(r) => factor_constant(r),
        Request::Factor(r) => factor(r),
        Request::Completions(shell) => completions(shell),
        Request::Man(out) => man(out.as_deref()),
    }
}

fn verify(r: req::Verify) -> Result<u8> {
    let total = verify::exponents(&r.config) * r.config.lobes.len() as u64;
    let progress = bar(total, "verifying", r.json);
    let report = verify::run(&r.config, &|| progress.inc(1));
    progress.finish_and_clear();
    print_out(&if r.json {
        report::json_pretty(&report)
    } else {
        report::verify_text(&report)
    })?;
    Ok(u8::from(!report.passed()))
}

fn derive(r: req::Derive) -> Result<u8> {
    let d = builtin::derivation(r.lobe)?;
    let cfg = check::CheckConfig {
        exact: r.exact,
        ..Default::default()
    };
    let checked = check::check(&d, &cfg, r.at);
    if let Some(path) = &r.certificate {
        let c = check::certificate(&d, &checked);
        report::files::write_file(path, report::json_pretty(&c).as_bytes())?;
    }
    print_out(&match r.format {
        DeriveFormat::Json => report::json_pretty(&checked),
        DeriveFormat::Markdown => report::derive_markdown(&checked, r.exact, r.at),
        DeriveFormat::Latex => report::derive_latex(&checked, r.exact, r.at),
        DeriveFormat::Text => report::derive_text(&checked, r.exact, r.at),
        DeriveFormat::Lean => report::lean::file(&[check::certificate(&d, &checked)]).0,
    })?;
    Ok(u8::from(!checked.holds))
}

fn certify(r: req::Certify) -> Result<u8> {
    let mut rows = Vec::new();
    let mut unreadable = false;
    for input in &r.inputs {
        let name = input.name();
        let parsed = input
            .read()
            .map_err(|e| format!("cannot read {name}: {e}"))
            .and_then(|b| {
                serde_json::from_slice::<brdfnorm::certificate::format::Certificate>(&b)
                    .map_err(|e| format!("{name}: not a certificate: {e}"))
            });
        match parsed {
            Ok(c) => match brdfnorm::certificate::check(&c) {
                Err(e @ brdfnorm::certificate::CertificateError::Format(_)) => {
                    eprintln!("brdfnorm: {name}: {e}");
                    unreadable = true;
                }
                v => rows.push((name, v)),
            },
            Err(e) => {
                // Named on stderr; the other files are still checked.
                eprintln!("brdfnorm: {e}");
                unreadable = true;
            }
        }
    }
    print_out(&if r.json {
        report::certify_json(&rows)
    } else {
        report::certify_text(&rows)
    })?;
    Ok(if unreadable {
        2
    } else {
        u8::from(rows.iter().any(|(_, v)| v.is_err()))
    })
}

fn check_files(r: req::Check) -> Result<u8> {
    let mut reports = Vec::new();
    let mut texts = Vec::new();
    let mut unreadable = false;
    for input in &r.inputs {
        let path = input.name();
        let bytes = input.read();
        let kind = r
            .kind
            .unwrap_or_else(|| brdfnorm::derivation::document::Kind::of_path(&path));
        let parsed = bytes
            .map_err(|e| format!("cannot read {path}: {e}"))
            .and_then(|b| {
                file::parse_document(&b, kind, r.domain.clone())
                    .map(|p| (p, String::from_utf8_lossy(&b).into_owned()))
                    .map_err(|e| report::document_error_text(&path, &e))
            });
        match parsed {
            Ok((parsed, text)) => {
                let progress = spinner(format!("checking {path}"), r.json);
                reports.push(user::check_file_with(&path, &parsed, &r.options));
                progress.finish_and_clear();
                texts.push(text);
            }
            Err(e) => {
                // One file that cannot be read stops no other: it is reported, and the run
                // exits 2 at the end.
                unreadable = true;
                if !r.json {
                    eprintln!("brdfnorm: {e}");
                }
                reports.push(user::FileReport::unreadable(&path, e));
                texts.push(String::new());
            }
        }
    }
    if let Some(dir) = &r.certificates {
        report::files::prepare_dir(dir)?;
        let mut names = std::collections::BTreeSet::new();
        for f in reports.iter().filter(|f| f.error.is_none()) {
            let stem = std::path::Path::new(&f.path)
                .file_name()
                .map_or("stdin".into(), |s| s.to_string_lossy().into_owned());
            // Two inputs of one name (a/x.md, b/x.md) get x.md.cert.json and x.md-2.cert.json.
            let name = (1..)
                .map(|k| match k {
                    1 => format!("{stem}.cert.json"),
                    k => format!("{stem}-{k}.cert.json"),
                })
                .find(|n| names.insert(n.clone()))
                .expect("an unused name");
            let c = user::certificate(f);
            report::files::write_atomic(dir, &name, report::json_pretty(&c).as_bytes())?;
        }
    }
    print_out(&if r.json {
        report::json_pretty(&reports)
    } else {
        let parts: Vec<String> = reports
            .iter()
            .zip(&texts)
            .filter(|(f, _)| f.error.is_none())
            .map(|(f, t)| report::check_text(f, t, r.skip_unreadable))
            .collect();
        parts.join("\n")
    })?;
    // A file none of whose math could be read was not read at all.
    let nothing_read = reports
        .iter()
        .any(|f| f.error.is_none() && f.lines.is_empty() && !f.unread.is_empty());
    if unreadable || nothing_read {
        return Ok(2);
    }
    Ok(u8::from(
        !reports.iter().all(|f| f.passes(r.skip_unreadable)),
    ))
}

fn bench(r: req::Bench) -> Result<u8> {
    let progress = spinner("measuring".into(), r.json);
    let points = speed_accuracy::run(&r.config, &|| progress.inc(1));
    progress.finish_and_clear();
    bundle::write(&r.out, &bundle::bench(&points)?)?;
    print_out(&if r.json {
        report::json_pretty(&points)
    } else {
        studies::bench_text(points.len(), &r.out)
    })?;
    Ok(0)
}

fn albedo_max(r: req::AlbedoMax) -> Result<u8> {
    let total = (r.lobes.len() * r.ns.len()) as u64;
    let progress = bar(total, "checking", r.json);
    let verdicts = albedo::maximum::check(&r.lobes, &r.ns, &|| progress.inc(1));
    progress.finish_and_clear();
    let verdicts = verdicts?;
    print_out(&if r.json {
        report::json_pretty(&verdicts)
    } else {
        studies::maximum_text(&verdicts)
    })?;
    Ok(u8::from(!verdicts.iter().all(|v| v.holds)))
}

fn albedo_peak(r: req::AlbedoPeak) -> Result<u8> {
    let progress = spinner("proving".into(), r.json);
    let mut findings = Vec::new();
    for &lobe in &r.lobes {
        findings.extend(albedo::peak::findings(
            lobe,
            &r.range.0,
            &r.range.1,
            &|| progress.inc(1),
        )?);
    }
    progress.finish_and_clear();
    // The interval route on the part of the range at n ≥ 0.
    let mut runs = Vec::new();
    let lo = r.range.0.clone().max(rug::Rational::from(0));
    if r.range.1 >= 0 {
        for &lobe in &r.lobes {
            let bar = bar(1000, &format!("boxes, {lobe}"), r.json);
            let start = std::time::Instant::now();
            let outcome =
                albedo::branch_and_bound::prove(lobe, &lo, &r.range.1, &r.from_deg, &|f| {
                    bar.set_position((f * 1000.0) as u64);
                });
            bar.finish_and_clear();
            runs.push(studies::BoxRun {
                lobe,
                seconds: start.elapsed().as_secs_f64(),
                outcome,
            });
        }
    }
    if let Some(path) = &r.certificate {
        let certs: Vec<_> = runs.iter().map(|x| &x.outcome.certificate).collect();
        report::files::write_file(path, report::json_pretty(&certs).as_bytes())?;
    }
    if let Some(dir) = &r.out {
        report::files::prepare_dir(dir)?;
        for run in &runs {
            let svg =
                report::chart::peak_margin(run.lobe, &run.outcome).map_err(report::Error::from)?;
            report::files::write_atomic(
                dir,
                &format!("peak-margin-{}.svg", run.lobe),
                svg.as_bytes(),
            )?;
        }
    }
    print_out(&if r.json {
        studies::peak_json(&findings, &runs)
    } else {
        studies::peak_text(&findings) + &studies::peak_boxes_text(&runs)
    })?;
    let proved = findings
        .iter()
        .all(|f| f.status == albedo::peak::Status::Proved)
        && runs
            .iter()
            .all(|x| x.outcome.verdict == albedo::branch_and_bound::Verdict::Proved);
    Ok(u8::from(!proved))
}

fn albedo_check(r: req::AlbedoCheck) -> Result<u8> {
    use albedo::box_check::{Certificate, check};
    let bytes = std::fs::read(&r.path).map_err(|source| Error::Read {
        path: r.path.clone(),
        source,
    })?;
    let certs: Vec<Certificate> =
        serde_json::from_slice(&bytes).map_err(|e| Error::NotABoxCertificate {
            path: r.path.clone(),
            reason: e.to_string(),
        })?;
    let progress = spinner("checking boxes".into(), r.json);
    let results: Vec<_> = certs.iter().map(check).collect();
    progress.finish_and_clear();
    print_out(&if r.json {
        studies::box_check_json(&results)
    } else {
        studies::box_check_text(&results)
    })?;
    Ok(u8::from(results.iter().any(std::result::Result::is_err)))
}

fn albedo_table(r: req::AlbedoTable) -> Result<u8> {
    let progress = bar(r.ns.len() as u64, "tabulating", r.json);
    let t = albedo::compensation::table(r.lobe, &r.ns, r.samples, r.quantity, &|| {
        progress.inc(1);
    });
    progress.finish_and_clear();
    let bytes = report::compensation::render(&t?, r.format)?;
    match &r.out {
        Some(path) => {
            report::files::write_file(path, &bytes)?;
        }
        None => print_out(&String::from_utf8_lossy(&bytes))?,
    }
    Ok(0)
}

fn albedo(r: req::Albedo) -> Result<u8> {
    let progress = spinner("integrating".into(), r.json);
    let rows = albedo::table(r.lobe, r.n.value(), &r.angles, r.digits, r.route);
    progress.finish_and_clear();
    let rows = rows?;
    if let Some(dir) = &r.chart {
        let mut ns = albedo::CHART_EXPONENTS.to_vec();
        let nf = rug::Float::with_val(53, r.n.value()).to_f64();
        if !ns.contains(&nf) {
            ns.push(nf);
        }
        bundle::write(
            dir,
            &bundle::albedo(r.lobe, &albedo::curves(r.lobe, &ns, 0.5)?)?,
        )?;
    }
    print_out(&if r.json {
        report::json_pretty(&report::AlbedoDocument {
            lobe: r.lobe,
            n: report::JsonExponent::new(&r.n.to_string(), r.n.value()),
            digits: r.digits,
            rows: &rows,
        })
    } else {
        studies::albedo_text(r.lobe, &r.n.to_string(), r.digits, &rows)
    })?;
    Ok(0)
}

fn doc(r: req::Doc) -> Result<u8> {
    let json = match &r.bench_data {
        Some(path) => std::fs::read_to_string(path).map_err(|source| Error::Read {
            path: path.clone(),
            source,
        })?,
        None => site::BENCH_DATA.to_string(),
    };
    let progress = spinner("generating the site".into(), false);
    let pages = match r.format {
        DocFormat::Html => site::html_site(&json).map(site::files),
        DocFormat::Latex => site::latex_document(),
        DocFormat::Markdown => site::markdown_site(&json).map(site::files),
    };
    progress.finish_and_clear();
    let pages = pages?;
    bundle::write(&r.out, &pages)?;
    print_out(&format!(
        "wrote {} pages under {}\n",
        pages.len(),
        r.out.display()
    ))?;
    Ok(0)
}

fn approx(r: req::Approx) -> Result<u8> {
    let Some(ns) = &r.at else {
        let analyses: Vec<approximations::Analysis> = approximations::for_lobe(r.lobe)
            .iter()
            .map(approximations::analyze)
            .collect::<brdfnorm::study::Result<_>>()?;
        print_out(&if r.json {
            report::json_pretty(&analyses)
        } else {
            studies::approximations_text(&analyses)
        })?;
        return Ok(0);
    };
    let rows = approximations::errors_at(r.lobe, ns)?;
    print_out(&if r.json {
        report::json_pretty(&rows)
    } else {
        studies::errors_at_text(r.lobe, &rows)
    })?;
    Ok(0)
}

fn stability(r: req::Stability) -> Result<u8> {
    let total: usize = r.lobes.iter().map(|&l| stability::exponents(l).len()).sum();
    let progress = bar(total as u64, "mapping", r.json);
    let samples = stability::run(&r.lobes, &|| progress.inc(1));
    progress.finish_and_clear();
    let rows = stability::summarize(&samples);
    bundle::write(&r.out, &bundle::stability(&samples, &rows, &r.lobes)?)?;
    print_out(&if r.json {
        report::json_pretty(&rows)
    } else {
        studies::stability_text(&rows)
    })?;
    Ok(0)
}

fn factor_table(r: req::FactorTable) -> Result<u8> {
    let (a, b) = r.range;
    let count = b.saturating_sub(a).saturating_add(1);
    let progress = spinner(format!("rounding {count} constants"), false);
    let rows = constants::table(r.lobe, a, b);
    progress.finish_and_clear();
    print_out(&shader::table_named(
        r.target,
        r.lobe,
        a,
        &rows?,
        r.name.as_deref(),
    ))?;
    Ok(0)
}

fn factor_constant(r: req::FactorConstant) -> Result<u8> {
    let c = constants::constant_for(r.lobe, &r.n.to_string(), &r.n)?;
    print_out(&shader::constant_named(r.target, &c, r.name.as_deref()))?;
    Ok(0)
}

fn factor(r: req::Factor) -> Result<u8> {
    let exact_form = if r.exact {
        let e = closed::energy::<rug::Rational>(r.lobe, r.n.exact_integer()?)?;
        Some(match r.quantity {
            Quantity::Energy => e.to_string(),
            Quantity::Factor => e.factor().to_string(),
        })
    } else {
        None
    };
    // Digits unless only the exact form was asked for (JSON always carries them).
    let digits = match (r.digits, &exact_form) {
        (Some(d), _) => Some(d),
        (None, None) => Some(50),
        (None, Some(_)) if r.json => Some(50),
        (None, Some(_)) => None,
    };
    let value = match digits {
        Some(d) => {
            let progress = spinner(format!("computing {d} digits"), d < 100_000 && !r.json);
            let v = brdfnorm::lobe::digits(r.lobe, r.quantity, &r.n, d);
            progress.finish_and_clear();
            Some((d, v?.to_string()))
        }
        None => None,
    };
    match (r.json, value) {
        (true, Some((digits, value))) => print_out(&report::json_pretty(&report::FactorValue {
            lobe: r.lobe,
            n: report::JsonExponent::new(&r.n.to_string(), r.n.value()),
            quantity: match r.quantity {
                Quantity::Energy => "energy",
                Quantity::Factor => "factor",
            },
            digits,
            value,
            exact: exact_form,
        }))?,
        (_, value) => {
            let lines: Vec<String> = exact_form
                .into_iter()
                .chain(value.map(|(_, v)| v))
                .collect();
            print_out(&(lines.join("\n") + "\n"))?;
        }
    }
    Ok(0)
}

fn completions(shell: clap_complete::Shell) -> Result<u8> {
    let mut buf = Vec::new();
    clap_complete::generate(shell, &mut Cli::command(), "brdfnorm", &mut buf);
    print_out(&String::from_utf8_lossy(&buf))?;
    Ok(0)
}

/// One roff page. Rendering into a Vec cannot fail; clap_mangen's only error is the writer's.
fn roff(cmd: clap::Command) -> Vec<u8> {
    let mut buf = Vec::new();
    match clap_mangen::Man::new(cmd).render(&mut buf) {
        Ok(()) | Err(_) => buf,
    }
}

fn man(out: Option<&std::path::Path>) -> Result<u8> {
    let Some(dir) = out else {
        print_out(&String::from_utf8_lossy(&roff(Cli::command())))?;
        return Ok(0);
    };
    // The page names the main page's SEE ALSO gives: brdfnorm-<command>(1). Built, so that the
    // generated `help` command is among the subcommands too.
    let mut main = Cli::command();
    main.build();
    let mut pages = vec![bundle::File {
        name: "brdfnorm.1".into(),
        bytes: roff(main.clone()),
    }];
    for sub in main.get_subcommands() {
        let name = format!("brdfnorm-{}", sub.get_name());
        // `help` lists the commands again as its own subcommands; its page says what it does
        // and refers to the commands' pages, not to brdfnorm-help-<command>(1).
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
    bundle::write(dir, &pages)?;
    Ok(0)
}

/// Writes to standard output: an error is reported, a closed pipe (`| head`) ends quietly.
fn print_out(s: &str) -> Result<(), report::Error> {
    report::files::write_stdout(s.as_bytes())
}
