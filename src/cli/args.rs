//! The command line: every subcommand and flag, with typed values (clap's `ValueEnum` and value
//! parsers), so that a bad value is refused by clap in one line before any work starts.

use std::path::PathBuf;

use brdfnorm::lobe::{Exponent, Lobe, parse_range};
use brdfnorm::numeric::precision::MAX_DIGITS;
use brdfnorm::report::shader::Format;
use brdfnorm::study::speed_accuracy::Method;
use clap::{Args, Parser, Subcommand, ValueEnum};

const LOBES: &str = "Lobes (F(n) = 1/E(n), the factor that makes the energy at L = N equal 1):
  phong             cosⁿθ                 F = (n+1)/(2π)
  phong-brdf        cosⁿθ·cos θ           F = (n+2)/(2π)
  blinn-phong-brdf  cosⁿ(θ/2)·cos θ       F = (n+2)(n+4)/(8π(2^(−n/2)+n))
                    the lobe engines approximate with (n+8)/(8π)
  blinn-phong       cosⁿ(θ/2), no cos θ   F = (n+2)/(8π(1 − 2^(−(n+2)/2)))
blinn-phong and blinn-phong-brdf differ by 11% at n = 32: `brdfnorm doc` writes the
derivations and the mathematics as pages (`brdfnorm derive LOBE` prints one).";

/// The `brdfnorm` command line.
#[derive(Parser)]
#[command(
    name = "brdfnorm",
    version,
    about = "Derive and verify the energy-normalization factors of specular lobes, exactly.",
    after_help = LOBES
)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The four lobes, as the command line names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum LobeArg {
    /// cosⁿθ, original Phong: F = (n+1)/(2π)
    Phong,
    /// cosⁿθ·cos θ, modified Phong as a BRDF: F = (n+2)/(2π)
    PhongBrdf,
    /// cosⁿ(θ/2)·cos θ, Blinn-Phong as a BRDF: F = (n+2)(n+4)/(8π(2^(−n/2)+n)) — the one engines approximate with (n+8)/(8π)
    BlinnPhongBrdf,
    /// cosⁿ(θ/2), original Blinn-Phong without the cos θ: F = (n+2)/(8π(1 − 2^(−(n+2)/2)))
    BlinnPhong,
}

impl From<LobeArg> for Lobe {
    fn from(l: LobeArg) -> Lobe {
        match l {
            LobeArg::Phong => Lobe::Phong,
            LobeArg::PhongBrdf => Lobe::PhongBrdf,
            LobeArg::BlinnPhongBrdf => Lobe::BlinnPhongBrdf,
            LobeArg::BlinnPhong => Lobe::BlinnPhong,
        }
    }
}

/// Lobes given with `--lobe` (repeatable), all four when none is.
#[derive(Args)]
pub struct Lobes {
    /// Lobe (repeatable). Default: all four.
    #[arg(long = "lobe", value_name = "LOBE", value_enum)]
    lobe: Vec<LobeArg>,
}

impl Lobes {
    /// The lobes asked for, or `default` when none was.
    pub fn or(&self, default: &[Lobe]) -> Vec<Lobe> {
        if self.lobe.is_empty() {
            default.to_vec()
        } else {
            self.lobe.iter().map(|&l| l.into()).collect()
        }
    }
}

/// `--json`: one JSON document on standard output, and no progress display.
#[derive(Args, Clone, Copy)]
pub struct Json {
    /// Print one JSON document instead of text (and show no progress).
    #[arg(long)]
    pub json: bool,
}

/// An integer exponent range A..=B, read with negative starts allowed (`-8..=8`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Range(pub i64, pub i64);

fn range(s: &str) -> Result<Range, brdfnorm::lobe::Error> {
    parse_range(s).map(|(a, b)| Range(a, b))
}

/// A name every shader language and Rust accept for a constant.
fn shader_name(s: &str) -> Result<String, brdfnorm::report::Error> {
    if brdfnorm::report::shader::valid_identifier(s) {
        Ok(s.to_string())
    } else {
        Err(brdfnorm::report::Error::NotAName(s.to_string()))
    }
}

fn exponent(s: &str) -> Result<Exponent, brdfnorm::lobe::Error> {
    s.parse()
}

/// An exponent, or a range A..=B of integer exponents.
#[derive(Clone, Debug)]
pub enum ExponentOrRange {
    /// One exponent, any real typed exactly.
    One(Exponent),
    /// Every integer in A..=B.
    Range(Range),
    /// A..=B with real ends (for a stepped sweep).
    RealRange(Exponent, Exponent),
    /// A comma-separated list of exponents.
    List(Vec<Exponent>),
}

/// As typed back: `n`, `A..=B`, or `a,b,c` (for messages that name a form not allowed).
impl std::fmt::Display for ExponentOrRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExponentOrRange::One(e) => write!(f, "{e}"),
            ExponentOrRange::Range(r) => write!(f, "{}..={}", r.0, r.1),
            ExponentOrRange::RealRange(a, b) => write!(f, "{a}..={b}"),
            ExponentOrRange::List(l) => {
                let items: Vec<String> = l.iter().map(ToString::to_string).collect();
                f.write_str(&items.join(","))
            }
        }
    }
}

fn exponent_or_range(s: &str) -> Result<ExponentOrRange, brdfnorm::lobe::Error> {
    if s.contains(',') {
        return s
            .split(',')
            .map(exponent)
            .collect::<Result<Vec<_>, _>>()
            .map(ExponentOrRange::List);
    }
    if s.contains("..") {
        range(s).map(ExponentOrRange::Range).or_else(|e| {
            // Real ends, inclusive only: "0.5..=300".
            match s.split_once("..=") {
                Some((a, b)) => Ok(ExponentOrRange::RealRange(exponent(a)?, exponent(b)?)),
                None => Err(e),
            }
        })
    } else {
        exponent(s).map(ExponentOrRange::One)
    }
}

/// A number of degrees (or, with `albedo --table`, a sample count); the range is checked by the
/// command, since the two readings differ.
fn angle(s: &str) -> Result<f64, brdfnorm::albedo::Error> {
    s.trim()
        .parse()
        .map_err(|_| brdfnorm::albedo::Error::NotAnAngle(s.to_string()))
}

/// `derive --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DeriveFormat {
    /// Plain text.
    Text,
    /// Markdown with GitHub math.
    Markdown,
    /// A standalone LaTeX document.
    Latex,
    /// One JSON document.
    Json,
    /// The certified steps as Lean 4 theorems (docs/certificate.md).
    Lean,
}

/// `doc --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DocFormat {
    /// Markdown pages with GitHub math.
    Markdown,
    /// Static HTML pages, math as MathML, no network needed.
    Html,
    /// One standalone brdfnorm.tex with the lobe pages.
    Latex,
}

/// A `--time-limit` that is not a number of seconds in (0, 86400].
#[derive(Debug, thiserror::Error)]
#[error("'{0}' is not a number of seconds in (0, 86400]")]
pub struct TimeLimitError(String);

/// `--time-limit`: a positive number of seconds, at most a day.
fn time_limit(s: &str) -> Result<f64, TimeLimitError> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= 86_400.0 => Ok(v),
        _ => Err(TimeLimitError(s.to_string())),
    }
}

/// The kind of document `check --format` reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum CheckFormat {
    /// Plain `.deriv` text (and shader-style code).
    Deriv,
    /// LaTeX.
    Tex,
    /// Markdown.
    Md,
    /// A Jupyter notebook.
    Ipynb,
}

/// `check --require`: the weakest check that confirms a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RequireArg {
    /// Equal as expressions of the kernel's class for all n.
    Symbolic,
    /// Equal as exact numbers at each integer n of the range.
    Exact,
    /// Equal to D digits at sample points.
    Numeric,
}

/// f32 or f64 on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BinaryArg {
    /// IEEE binary32.
    F32,
    /// IEEE binary64.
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

impl From<RequireArg> for brdfnorm::derivation::check::Strength {
    fn from(r: RequireArg) -> Self {
        match r {
            RequireArg::Symbolic => Self::Symbolic,
            RequireArg::Exact => Self::Exact,
            RequireArg::Numeric => Self::Numeric,
        }
    }
}

/// A shell for `completions`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ShellArg {
    /// GNU Bash.
    Bash,
    /// Z shell.
    Zsh,
    /// fish.
    Fish,
    /// PowerShell.
    Powershell,
}

impl From<ShellArg> for clap_complete::Shell {
    fn from(s: ShellArg) -> Self {
        match s {
            ShellArg::Bash => Self::Bash,
            ShellArg::Zsh => Self::Zsh,
            ShellArg::Fish => Self::Fish,
            ShellArg::Powershell => Self::PowerShell,
        }
    }
}

/// A method of the speed-against-accuracy study, by its name (`Method::name`), with clap's list
/// of the names and its "did you mean".
fn method() -> impl clap::builder::TypedValueParser<Value = Method> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(Method::ALL.map(Method::name))
        .try_map(|s| s.parse::<Method>())
}

/// The subcommands.
#[derive(Subcommand)]
pub enum Command {
    /// Check, for every lobe and integer n in a range, that the closed form and direct integration
    /// agree exactly and that the digits printed equal the correctly rounded direct integral.
    #[command(
        after_help = "Examples:\n  brdfnorm verify\n  brdfnorm verify --lobe blinn-phong-brdf --n -8..=64 --digits 100\n  brdfnorm verify --n 0..=10000 --json > report.json\n\nExit status: 0 all checks passed, 1 a check failed or an internal failure, 2 bad input."
    )]
    Verify {
        #[command(flatten)]
        lobes: Lobes,
        /// Exponent range A..=B.
        #[arg(long, value_name = "A..=B", default_value = "0..=256", allow_hyphen_values = true, value_parser = range)]
        n: Range,
        /// Significant digits of the digit checks.
        #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u64).range(1..=MAX_DIGITS))]
        digits: u64,
        #[command(flatten)]
        json: Json,
    },
    /// Derive a lobe's closed form step by step with the symbolic kernel, checking every step
    /// symbolically for all n, exactly for each integer n in a range, and numerically at real n.
    #[command(
        after_help = "Examples:\n  brdfnorm derive blinn-phong-brdf\n  brdfnorm derive phong --n 5            # each step's exact value at n = 5\n  brdfnorm derive blinn-phong --n -2      # ln 2 at the exceptional exponent\n  brdfnorm derive blinn-phong-brdf --format latex > bp.tex\n\nExit status: 0 every step holds, 1 a step is false or an internal failure, 2 bad input."
    )]
    Derive {
        /// The lobe.
        #[arg(value_enum)]
        lobe: LobeArg,
        /// Output format.
        #[arg(long, value_enum, default_value = "text")]
        format: DeriveFormat,
        /// Also show each step's exact value at this integer n.
        #[arg(long, allow_hyphen_values = true, value_parser = exponent)]
        n: Option<Exponent>,
        /// Integer range of the exact check (|n| ≤ 10000).
        #[arg(long = "exact", value_name = "A..=B", default_value = "-8..=64", allow_hyphen_values = true, value_parser = range)]
        exact: Range,
        /// Also write the certificate of every step proved for all n (JSON, docs/certificate.md),
        /// for `brdfnorm certify` or any checker of the format.
        #[arg(long, value_name = "FILE")]
        certificate: Option<PathBuf>,
    },
    /// Check derivations written in the .deriv format, LaTeX or Markdown, line by line: each line
    /// must equal the one before it (symbolically when both are in the kernel's class, else exactly
    /// per integer n, else numerically), and the first false step is reported with a witness n.
    #[command(
        after_help = "Examples:\n  brdfnorm check examples/derivations/*.deriv\n  brdfnorm check my-notes.deriv --n 0..=1000 --digits 40\n  brdfnorm check notes.tex post.md --json\n  brdfnorm check post.md --certificate certs && brdfnorm certify certs/*.json\n  pandoc -t markdown paper.docx | brdfnorm check - --format md\n\nWhat is read: display math of LaTeX (align, equation, gather, multline, \\[ … \\], $$ … $$ and\ntheir inner aligned/split/array), Markdown ($$ … $$, \\[ … \\], ```math and ```deriv fences,\nenvironments written directly, in lists and quotes), notebooks (.ipynb Markdown cells) and\nplain text. Annotations after \\quad, \\text{…} or a comma are prose; one that states a domain\n(n > -1) is the chain's domain. \\approx, \\le and other relations are reported, not checked.\nMath that cannot be read is listed with its position and reason.\n\nExit status: 0 every chain was read and every step holds; 1 a step is false or not decided,\nor some math was not read (unless --skip-unreadable), or an internal failure; 2 a file cannot\nbe read at all, or none of its math could be read (the other files are still checked)."
    )]
    Check {
        /// The files (.deriv, .tex, .md, .ipynb; '-' reads standard input).
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Read every file as this kind, whatever its extension.
        #[arg(long, value_enum)]
        format: Option<CheckFormat>,
        /// Pass on the chains that could be read, listing what was skipped, instead of failing.
        #[arg(long)]
        skip_unreadable: bool,
        /// Seconds one step may take before it is reported "not decided: time limit".
        #[arg(long, value_name = "SECONDS", default_value_t = 5.0, value_parser = time_limit)]
        time_limit: f64,
        /// Integer range of the exact check (clipped to the file's domain; |n| ≤ 20000).
        #[arg(long, value_name = "A..=B", default_value = "-8..=64", allow_hyphen_values = true, value_parser = range)]
        n: Range,
        /// Digits of the numeric check.
        #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(u64).range(1..=1000))]
        digits: u64,
        #[command(flatten)]
        json: Json,
        /// Seed of the numeric sample points (default: drawn from the OS; printed in the report).
        #[arg(long)]
        seed: Option<u64>,
        /// The weakest check that confirms a step.
        #[arg(long, value_enum, default_value = "numeric")]
        require: RequireArg,
        /// The exponent's domain for every chain, overriding the file's: 'real > -1',
        /// 'integer >= 0'.
        #[arg(long, allow_hyphen_values = true)]
        domain: Option<String>,
        /// Also write, into DIR, the certificate of each file's steps proved for all n
        /// (DIR/<file name>.cert.json, docs/certificate.md), for `brdfnorm certify`.
        #[arg(long, value_name = "DIR")]
        certificate: Option<PathBuf>,
    },
    /// Re-verify certificates of symbolic verdicts with the small independent checker, which
    /// shares no code with the symbolic kernel: each integral's antiderivative by differentiation,
    /// each substitution, both sides as exact functions of n, and the claimed domain.
    #[command(after_help = "Examples:
  brdfnorm derive blinn-phong-brdf --certificate bp.json && brdfnorm certify bp.json
  brdfnorm certify certs/*.json --json

Exit status: 0 every certificate accepted, 1 a fact rejected or an internal failure, 2 a file
that is not a certificate (the others are still checked).")]
    Certify {
        /// Certificate files ('-' reads standard input).
        #[arg(required = true)]
        files: Vec<PathBuf>,
        #[command(flatten)]
        json: Json,
    },
    /// Time every way of computing J(n) = ∫₀¹ f(t) dt — the quadrature rules along their cost
    /// ladders, the exact route and the closed form — and score the correct digits; write CSV,
    /// JSON and SVG charts.
    #[command(
        after_help = "Examples:\n  brdfnorm bench\n  brdfnorm bench --lobe phong --n 1,10,100,1000 --method gauss-kronrod --method tanh-sinh-f64\n  brdfnorm bench --digits 50,100,1000 --out bench-out --json > points.json\n\nWrites DIR/points.csv, DIR/points.json, DIR/digits-vs-time-<lobe>-n<N>.svg,\nDIR/digits-vs-n-<lobe>.svg and DIR/claimed-vs-actual.svg."
    )]
    Bench {
        /// Lobe (repeatable). Default: blinn-phong-brdf.
        #[arg(long = "lobe", value_name = "LOBE", value_enum)]
        lobes: Vec<LobeArg>,
        /// Exponents, comma-separated integers in 0..=100000.
        #[arg(long, value_delimiter = ',', default_value = "10,1000", value_parser = clap::value_parser!(i64).range(0..=100_000))]
        n: Vec<i64>,
        /// Digit targets of the arbitrary-precision methods, comma-separated (1..=10000).
        #[arg(long, value_delimiter = ',', default_value = "50,100,1000", value_parser = clap::value_parser!(u64).range(1..=10_000))]
        digits: Vec<u64>,
        /// Method (repeatable). Default: all.
        #[arg(long = "method", value_name = "METHOD", value_parser = method())]
        methods: Vec<Method>,
        /// Output directory.
        #[arg(long, default_value = "bench-out")]
        out: PathBuf,
        /// Repeats per point (best time kept).
        #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
        repeats: u32,
        #[command(flatten)]
        json: Json,
    },
    /// Print the normalization factor F(n) (or the energy E(n)) correctly rounded, or exactly;
    /// or as a shader constant or lookup table, correctly rounded to f32/f64.
    #[command(
        after_help = "Examples:\n  brdfnorm factor blinn-phong-brdf --n 37\n  brdfnorm factor blinn-phong-brdf --n 37 --format glsl\n  brdfnorm factor blinn-phong-brdf --table 0..=255 --format hlsl\n  brdfnorm factor phong --n 10 --format rust --type f64\n  brdfnorm factor blinn-phong-brdf --n 1 --exact      # (15/4 − 15/8·√2)/π\n  brdfnorm factor blinn-phong --n -2 --exact          # 1/(π·(4·ln 2))\n  brdfnorm factor blinn-phong-brdf --n -1.999999999999 --digits 40\n\nn is read exactly as typed (a decimal or a fraction is a rational, never rounded through f64)."
    )]
    Factor {
        /// The lobe.
        #[arg(value_enum)]
        lobe: LobeArg,
        /// The exponent: an integer, a decimal (-1.5, 2e-12) or a fraction (3/2).
        #[arg(long, allow_hyphen_values = true, required_unless_present = "table", value_parser = exponent)]
        n: Option<Exponent>,
        /// Significant digits, correctly rounded (default 50); with --exact, printed after the
        /// exact value.
        #[arg(long, value_parser = clap::value_parser!(u64).range(1..=MAX_DIGITS), conflicts_with_all = ["format", "table"])]
        digits: Option<u64>,
        /// Print the exact value (integer n only) instead of digits.
        #[arg(long, conflicts_with_all = ["format", "table"])]
        exact: bool,
        /// Print the energy E(n) rather than the factor F(n) = 1/E(n).
        #[arg(long, conflicts_with_all = ["format", "table"])]
        energy: bool,
        /// Emit F(n) correctly rounded to the target type, as a value or a source constant.
        #[arg(long, value_enum)]
        format: Option<Format>,
        /// The type of a source constant (glsl, hlsl, wgsl, rust).
        #[arg(long = "type", value_enum, default_value = "f32", requires = "format")]
        ty: BinaryArg,
        /// A lookup table for the integer exponents A..=B instead of one constant.
        #[arg(long, value_name = "A..=B", conflicts_with = "n", allow_hyphen_values = true, value_parser = range)]
        table: Option<Range>,
        /// The name of the emitted constant or array (default: made from the lobe and the exact
        /// exponent, e.g. BLINN_PHONG_BRDF_NORM_1_OVER_3 for n = 1/3).
        #[arg(long, requires = "format", value_parser = shader_name)]
        name: Option<String>,
        /// One JSON document: lobe, n (exact and as a number), quantity, digits, value, and the
        /// exact form with --exact. Combines with --exact, --energy, --digits.
        #[arg(long, conflicts_with_all = ["format", "table"])]
        json: bool,
    },
    /// The error of common approximations of F(n) (e.g. (n+8)/(8π)) against the exact factor:
    /// the largest over- and underestimate with the exponent where each occurs and a table, or
    /// with --n the error at one exponent or over a range.
    #[command(
        after_help = "Examples:\n  brdfnorm approx blinn-phong-brdf\n  brdfnorm approx blinn-phong-brdf --n 32\n  brdfnorm approx blinn-phong-brdf --n 0..=16\n  brdfnorm approx phong --json"
    )]
    Approx {
        /// The lobe.
        #[arg(value_enum)]
        lobe: LobeArg,
        /// The error at this exponent (any real), or at each integer of A..=B (at most 10000).
        #[arg(long, value_name = "N|A..=B", allow_hyphen_values = true, value_parser = exponent_or_range)]
        n: Option<ExponentOrRange>,
        #[command(flatten)]
        json: Json,
    },
    /// Directional energy E(α) for light at polar angle α: the table E(α)/E(0) = F(n)·E(α) to D
    /// digits (two independent computations agreeing), a chart, or the check that the maximum
    /// is at α = 0.
    #[command(
        after_help = "Examples:\n  brdfnorm albedo blinn-phong-brdf --n 16\n  brdfnorm albedo phong --n 10 --angles 0,45,80 --digits 30 --json\n  brdfnorm albedo blinn-phong --n 64 --out albedo-out\n  brdfnorm albedo --check-max --n 0..=256\n  brdfnorm albedo --prove-max --n 0..=1024 --certificate peak.json\n  brdfnorm albedo --check-certificate peak.json\n  brdfnorm albedo blinn-phong-brdf --table --n 1..=256 --angles 64 --format exr --out comp.exr\n  brdfnorm albedo phong --table --n 1,4,16 --angles 32 --ratio --format glsl"
    )]
    Albedo {
        /// The lobe (all four with --check-max or --prove-max when omitted).
        #[arg(value_enum, required_unless_present_any = ["check_max", "prove_max", "check_certificate"])]
        lobe: Option<LobeArg>,
        /// The exponent (a number); with --check-max a range A..=B, ends real (default 0..=256);
        /// with --prove-max a range A..=B (default -4..=1024); with --table a list N1,N2,… or an
        /// integer range A..=B.
        #[arg(long, allow_hyphen_values = true, required_unless_present_any = ["check_max", "prove_max", "check_certificate"], value_parser = exponent_or_range)]
        n: Option<ExponentOrRange>,
        /// Light angles in degrees, comma-separated, each in [0, 90); with --table, the number K
        /// of samples per row (uniform in cos α, at the texel centres (j + ½)/K).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = angle, conflicts_with = "check_max")]
        angles: Vec<f64>,
        /// Significant digits, correctly rounded (1..=60).
        #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u64).range(1..=60), conflicts_with = "check_max")]
        digits: u64,
        #[command(flatten)]
        json: Json,
        /// Write DIR/albedo-<lobe>.svg: F(n)·E(α) for n ∈ {1, 4, 16, 64, 256} and the given n;
        /// with --table, the file to write the table to (required for exr; default: stdout);
        /// with --prove-max, DIR/peak-margin-<lobe>.svg, the certified margin over (n, α).
        #[arg(long, conflicts_with = "check_max")]
        out: Option<PathBuf>,
        /// Write an energy-compensation table: 1/E(α) (or E(α)/E(0) with --ratio) per exponent
        /// and per sample of cos α, each entry correctly rounded to f32.
        #[arg(long, conflicts_with_all = ["check_max", "cross_check", "digits"])]
        table: bool,
        /// With --table: E(α)/E(0), the albedo of the normalized lobe, instead of 1/E(α).
        #[arg(long, requires = "table")]
        ratio: bool,
        /// With --table: the table's format.
        #[arg(long, value_enum, requires = "table", default_value = "json")]
        format: brdfnorm::report::compensation::Format,
        /// Decide for every n in the range whether E(α) ≤ E(0) for all α.
        #[arg(long)]
        check_max: bool,
        /// What is proved of E(α) ≤ E(0) for all α, range by range of n: the theorem, its route,
        /// and the evidence computed on enclosures (certified counterexamples where it fails).
        /// Also the interval route on the range's part at n ≥ 0: boxes of n × α from --from-deg
        /// to 90°, each proved on enclosures. Exit status 0 when every range and every lobe's
        /// boxes are proved, 1 when a range is refuted or undefined or a box is not proved.
        #[arg(long, conflicts_with_all = ["check_max", "table", "cross_check", "angles", "step"])]
        prove_max: bool,
        /// With --prove-max: the smallest light angle of the interval route, degrees (default
        /// 5; the strip below it rests on the theorems alone).
        #[arg(long, requires = "prove_max")]
        from_deg: Option<String>,
        /// With --prove-max: write the interval route's boxes and enclosures to FILE (JSON, one
        /// certificate per lobe) for `albedo --check-certificate`.
        #[arg(long, requires = "prove_max")]
        certificate: Option<PathBuf>,
        /// Re-verify a certificate written by `--prove-max --certificate` with the checker's own
        /// enclosures. Exit status 0 when every box holds, 1 when one fails.
        #[arg(long, conflicts_with_all = ["check_max", "prove_max", "table", "cross_check", "angles", "out", "step", "n"])]
        check_certificate: Option<PathBuf>,
        /// With --check-max: the step through the range (any positive real, default 1), e.g.
        /// `--n 0.5..=300 --step 0.25`.
        #[arg(long, requires = "check_max", value_parser = exponent)]
        step: Option<Exponent>,
        /// Also run the second, independent computation (quadrature: seconds per value) and
        /// count the two's disagreement in the bound; the table then shows their agreement.
        #[arg(long, conflicts_with = "check_max")]
        cross_check: bool,
    },
    /// Generate the verified documentation site (Markdown with GitHub math): an index, and per
    /// lobe the checked derivation, F(n) exactly and to 20 digits, f32 constants and the
    /// approximation errors. Deterministic: regenerating reproduces it byte for byte.
    #[command(after_help = "Examples:\n  brdfnorm doc --out docs/site")]
    Doc {
        /// Output directory (created if missing; files it does not write are left alone).
        #[arg(long, default_value = "docs/site")]
        out: PathBuf,
        /// Bench data for the speed charts (`brdfnorm bench --json`); default: the committed run
        /// docs/bench/points.json, built into the binary, so `doc` works from any directory.
        #[arg(long)]
        bench_data: Option<PathBuf>,
        /// The pages' format.
        #[arg(long, value_enum, default_value = "markdown")]
        format: DocFormat,
    },
    /// The stability map: every evaluation form of F(n) in f32 and f64, and the f64 quadrature
    /// rules and Monte Carlo, against the correctly rounded value over real n from −6 to 10⁷.
    #[command(
        after_help = "Examples:\n  brdfnorm stability\n  brdfnorm stability --lobe blinn-phong-brdf --out stab --json\n\nWrites DIR/stability.csv, DIR/stability.json, DIR/summary.txt and DIR/stability-<lobe>.svg."
    )]
    Stability {
        #[command(flatten)]
        lobes: Lobes,
        /// Output directory.
        #[arg(long, default_value = "stability-out")]
        out: PathBuf,
        #[command(flatten)]
        json: Json,
    },
    /// Print a shell completion script to standard output.
    #[command(
        after_help = "Examples:\n  brdfnorm completions bash > ~/.local/share/bash-completion/completions/brdfnorm\n  brdfnorm completions zsh > ~/.zfunc/_brdfnorm\n  brdfnorm completions fish > ~/.config/fish/completions/brdfnorm.fish"
    )]
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: ShellArg,
    },
    /// Print the man page (roff) to standard output, or write a page per subcommand.
    #[command(
        after_help = "Examples:\n  brdfnorm man > brdfnorm.1 && man ./brdfnorm.1\n  brdfnorm man --out man/man1 && man -M man brdfnorm-check"
    )]
    Man {
        /// Write DIR/brdfnorm.1 and DIR/brdfnorm-<command>.1 for every command (the pages the
        /// main page refers to).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
}
