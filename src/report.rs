//! Text rendering of reports (JSON comes from their `Serialize` impls).

use std::fmt::Write;

use crate::verify::{Check, Report};

/// How many failures per lobe the text table lists.
pub const MAX_LISTED_FAILURES: usize = 5;

fn check_name(c: Check) -> &'static str {
    match c {
        Check::Routes => "closed form = direct integration",
        Check::Binomial => "binomial expansion = direct integration",
        Check::Divergence => "both routes agree on divergence",
        Check::EnergyDigits => "E digits: exact = big-float",
        Check::FactorDigits => "F digits: exact = big-float",
    }
}

/// The `verify` table, failures and summary line.
pub fn verify_text(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<18} {:>15} {:>8} {:>8} {:>7} {:>8} {:>9}",
        "lobe", "n", "skipped", "checks", "passed", "failed", "time"
    );
    for l in &r.lobes {
        let _ = writeln!(
            s,
            "{:<18} {:>15} {:>8} {:>8} {:>7} {:>8} {:>7.3} s",
            l.lobe.name(),
            format!("{}..={}", l.start, l.end),
            l.skipped,
            l.checks,
            l.passed,
            l.failures.len(),
            l.seconds
        );
    }
    for l in &r.lobes {
        for f in l.failures.iter().take(MAX_LISTED_FAILURES) {
            let _ = writeln!(s, "FAILED {} n = {}: {}", f.lobe, f.n, check_name(f.check));
            let _ = writeln!(s, "    expected {}", f.expected);
            let _ = writeln!(s, "    got      {}", f.got);
        }
        if l.failures.len() > MAX_LISTED_FAILURES {
            let _ = writeln!(
                s,
                "    … and {} more failures for {}",
                l.failures.len() - MAX_LISTED_FAILURES,
                l.lobe
            );
        }
    }
    let total: f64 = r.lobes.iter().map(|l| l.seconds).sum();
    if r.passed() {
        let _ = writeln!(
            s,
            "all {} checks passed: {} in the range, digits correctly rounded to {}, in {:.3} s",
            r.checks(),
            r.strength,
            r.digits,
            total
        );
    } else {
        let _ = writeln!(
            s,
            "{} of {} checks FAILED in {:.3} s",
            r.failed(),
            r.checks(),
            total
        );
    }
    s
}
