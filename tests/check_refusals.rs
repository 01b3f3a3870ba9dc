//! An outside audit of the promise "every unreadable construct gives its name and a suggestion;
//! every refusal category has a test": one test per message template the reader can refuse math
//! with (tokenizer, parser, document and file level), each on a small input an author might
//! write, asserting that the construct is listed as not read, where, that the reason names the
//! construct as written, and the suggestion where the message offers one. The rows of the
//! command table (`latex-commands.tsv`, class `outside`) are one category here; each row is tested
//! in `tests/latex_commands.rs`.

use brdfnorm::derivation::document::{Kind, Unread};
use brdfnorm::derivation::file::{DerivFile, MAX_FILE, MAX_LINE, parse_document};
use std::process::Command;

fn parse(kind: Kind, src: &str) -> DerivFile {
    parse_document(src.as_bytes(), kind, None)
        .unwrap_or_else(|e| panic!("the file is refused as a whole: {e}\n{src}"))
}

/// The one region of `src` that is not read.
fn the_unread(kind: Kind, src: &str) -> Unread {
    let f = parse(kind, src);
    assert_eq!(
        f.unread.len(),
        1,
        "expected exactly one region not read, got {:?}\n{src}",
        f.unread
    );
    f.unread[0].clone()
}

/// `src` has exactly one region not read, at `at` (line, column), whose reason contains every
/// one of `says` (the construct as written, then the suggestion, if any).
fn refused(kind: Kind, src: &str, at: (usize, usize), says: &[&str]) -> Unread {
    let u = the_unread(kind, src);
    assert_eq!(
        (u.line, u.column),
        at,
        "position of the refusal {:?}\n{src}",
        u.reason
    );
    for s in says {
        assert!(
            u.reason.contains(s),
            "the reason {:?} does not contain {s:?}\n{src}",
            u.reason
        );
    }
    u
}

/// A Markdown document with one display block holding `math` on its line 2.
fn display(math: &str) -> String {
    format!("$$\n{math}\n$$\n")
}

/// A `.deriv` document whose line 2 is `row`.
fn deriv(row: &str) -> String {
    format!("n: real\n{row}\n")
}

// ---- The tokenizer (src/derivation/tokens.rs) ----

#[test]
fn number_that_is_not_a_number() {
    refused(
        Kind::Deriv,
        &deriv("E = 1.2.3"),
        (2, 5),
        &["'1.2.3'", "is not a number"],
    );
}

#[test]
fn lookalike_word_spelling_a_function_outside_the_language() {
    // A word that is exactly one (`max`, as LaTeX without the backslash or code writes it) …
    refused(
        Kind::Markdown,
        &display(r"E = \int_0^1 max(x, 0)\,dx"),
        (2, 14),
        &[
            "'max' reads as the function 'max'",
            "outside the language",
            "(functions: cos, sin, sqrt, exp, ln",
        ],
    );
    // … and a word beginning with one (`tanx` is not t·a·n·x).
    refused(
        Kind::Deriv,
        &deriv("E = tanx"),
        (2, 5),
        &[
            "'tanx' reads as the function 'tan'",
            "(functions: cos, sin, sqrt, exp, ln",
        ],
    );
}

#[test]
fn function_glued_to_an_argument_it_cannot_split() {
    refused(
        Kind::Deriv,
        &deriv("f = sinax"),
        (2, 5),
        &[
            "unknown name 'sinax'",
            "write sin(ax) or sin ax if you mean the function sin",
        ],
    );
}

#[test]
fn command_without_its_argument() {
    // A fraction whose denominator was forgotten.
    refused(
        Kind::Markdown,
        &display(r"E = \frac{2\pi}"),
        (2, 5),
        &[r"'\frac' needs an argument"],
    );
}

#[test]
fn lone_backslash_at_the_end() {
    refused(
        Kind::Deriv,
        &deriv(r"E = 2π/(n+1) \"),
        (2, 14),
        &[r"a lone '\' at the end"],
    );
}

#[test]
fn norm_bars() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_0^1 \|x\|^n \, dx"),
        (2, 14),
        &[r"'\|'", "a norm is outside the language"],
    );
}

#[test]
fn escaped_literal_character() {
    refused(
        Kind::Markdown,
        &display(r"E = 2\pi \cdot 100\%"),
        (2, 19),
        &[r"'\%' is a literal character", "not math the checker reads"],
    );
}

#[test]
fn unknown_latex_command() {
    // `\dd` of the physics package, or any macro a document defines.
    refused(
        Kind::Markdown,
        &display(r"E = \int_0^1 x^n \dd{x}"),
        (2, 18),
        &[
            r"unknown LaTeX command '\dd'",
            "macros a document defines with \\newcommand are not expanded",
            "write the math they stand for",
        ],
    );
}

#[test]
fn operatorname_naming_a_function_outside_the_language() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_{-1}^1 \operatorname{sign}(x)\,x\,dx"),
        (2, 17),
        &[
            r"'\operatorname{sign}' is a function outside the language",
            "(functions: cos, sin, sqrt, exp, ln)",
        ],
    );
}

#[test]
fn environment_inside_a_row() {
    // Only a row the document reader does not take apart itself reaches the tokenizer with a
    // `\begin`: plain text with LaTeX pasted into it.
    refused(
        Kind::Deriv,
        &deriv(r"M = \begin{pmatrix} a & b \end{pmatrix}"),
        (2, 5),
        &[r"'\begin{pmatrix}' inside a row"],
    );
}

#[test]
fn font_around_an_expression() {
    refused(
        Kind::Markdown,
        &display(r"F = \frac{1}{2\pi} \mathrm{(n+1)}"),
        (2, 20),
        &[
            r"'\mathrm{(n+1)}'",
            r"a font names a symbol (\mathrm{d}, \mathit{BRDF})",
        ],
    );
}

#[test]
fn prose_inside_an_expression() {
    refused(
        Kind::Markdown,
        &display(r"E = \frac{\pi}{2} \left(1 - \text{albedo loss}\right)^2"),
        (2, 29),
        &[r"prose inside an expression: '\text{albedo loss}'"],
    );
}

#[test]
fn relation_command_inside_an_expression() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_{0 \le \theta \le \pi/2} \cos\theta \, d\theta"),
        (2, 13),
        &[r"'\le'", "inside an expression"],
    );
}

#[test]
fn command_outside_the_language_from_the_command_table() {
    // One row stands for the table: every row is tested in tests/latex_commands.rs.
    refused(
        Kind::Markdown,
        &display(r"E = \int_0^{\pi/4} \tan\theta \, d\theta"),
        (2, 20),
        &[
            r"'\tan'",
            "a function outside the language (functions: cos, sin, sqrt, exp, ln)",
        ],
    );
}

#[test]
fn sized_delimiter_without_a_delimiter() {
    refused(
        Kind::Markdown,
        &display(r"E = 2\pi\left"),
        (2, 9),
        &[r"'\left' without a delimiter"],
    );
}

#[test]
fn named_delimiter_outside_the_language() {
    refused(
        Kind::Markdown,
        &display(r"E = \left\langle n, l \right\rangle"),
        (2, 5),
        &[
            r"the delimiter '\left\langle' is outside the language",
            r"(delimiters: ( ) [ ] \{ \} | .)",
        ],
    );
}

#[test]
fn unsupported_delimiter_character() {
    refused(
        Kind::Markdown,
        &display(r"E = \frac{2\pi}{3} \big/ (n+1)"),
        (2, 20),
        &[r"unsupported delimiter '\big/'"],
    );
}

#[test]
fn relation_character_inside_an_expression() {
    refused(
        Kind::Deriv,
        &deriv("E = ∫_{0≤x≤1} x dx"),
        (2, 9),
        &["the relation '≤' inside an expression"],
    );
}

#[test]
fn unexpected_character() {
    refused(
        Kind::Deriv,
        "n: integer >= 0\nF = n! / 2\n",
        (2, 6),
        &["unexpected character '!'"],
    );
}

// ---- The parser (src/derivation/parser.rs) ----

#[test]
fn expected_closing_delimiter_or_bound() {
    // `expect`: an unclosed parenthesis, reported just after the end of the expression …
    refused(
        Kind::Deriv,
        &deriv("E = (n+2"),
        (2, 9),
        &["expected ')', found the end of the line"],
    );
    // … and an integral with one bound, at what stands where the other should be.
    refused(
        Kind::Markdown,
        &display(r"E = \int_0 x^n\,dx"),
        (2, 12),
        &["expected '^', found 'x'"],
    );
}

#[test]
fn trailing_token_after_a_complete_expression() {
    refused(
        Kind::Deriv,
        &deriv("E = (n+1))"),
        (2, 10),
        &["expected an operator or the end of the line, found ')'"],
    );
}

#[test]
fn bound_that_is_not_a_value() {
    refused(
        Kind::Deriv,
        &deriv("E = ∫_0^√2 x dx"),
        (2, 9),
        &["expected a bound (a number, π, or {…}), found '√'"],
    );
}

#[test]
fn evaluation_bar_without_bounds() {
    refused(
        Kind::Markdown,
        &display(r"E = \left. \frac{x^{n+1}}{n+1} \right|"),
        (2, 39),
        &["expected '_' and the bounds of the evaluation, found the end of the line"],
    );
}

#[test]
fn int_call_without_its_variable() {
    refused(
        Kind::Deriv,
        &deriv("E = int(x^n, 1, 0, 1)"),
        (2, 14),
        &["expected the integration variable, found the number 1"],
    );
}

#[test]
fn pow_without_parentheses() {
    refused(
        Kind::Deriv,
        &deriv("E = pow x"),
        (2, 9),
        &["expected '(' after pow, found 'x'"],
    );
}

#[test]
fn differential_used_as_a_value() {
    refused(
        Kind::Deriv,
        &deriv("E = ∫_0^1 x^n * dx"),
        (2, 17),
        &["expected a value (a differential closes an integral), found 'dx'"],
    );
}

#[test]
fn missing_operand() {
    refused(
        Kind::Deriv,
        &deriv("E = 2 + * 3"),
        (2, 9),
        &["expected a number, a name, '(' or an integral, found '*'"],
    );
}

#[test]
fn function_without_its_argument() {
    // The identity written without its variable.
    refused(
        Kind::Markdown,
        &display(r"\sin^2 + \cos^2 = 1"),
        (2, 8),
        &["expected the argument of sin, found '+'"],
    );
}

#[test]
fn hemisphere_integral_missing_its_second_angle() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_{H^2} \cos\theta \sin\theta \, d\theta"),
        (2, 41),
        &["expected 'dφ' after 'dθ' (over the hemisphere both angles are integrated)"],
    );
}

#[test]
fn hemisphere_integral_closed_by_another_differential() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_\Omega \cos\theta \, dx"),
        (2, 31),
        &["expected 'dω' closing the hemisphere integral, found 'dx'"],
    );
}

#[test]
fn missing_differential() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_0^1 x^n"),
        (2, 17),
        &[
            "expected the differential (dx, dθ, dt, …) closing the integral, found the end of the line",
        ],
    );
}

#[test]
fn expression_nested_too_deep() {
    let row = format!("E = {}1{}", "(".repeat(205), ")".repeat(205));
    refused(
        Kind::Deriv,
        &deriv(&row),
        (2, 71),
        &["expression nested more than 200 levels deep"],
    );
}

#[test]
fn bold_vector() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_\Omega (\mathbf{n}\cdot\mathbf{l})^n \, d\omega"),
        (2, 18),
        &[
            "'n' in bold is a vector: vectors are outside the language",
            "write the angle, e.g. cos θ for n·l",
        ],
    );
}

#[test]
fn double_integral_not_over_the_hemisphere() {
    refused(
        Kind::Markdown,
        &display(r"E = \iint_{A} f \, dA"),
        (2, 5),
        &[
            r"\iint is read over Ω only (\iint_\Omega f \,d\omega)",
            r"write two \int for other domains",
        ],
    );
}

#[test]
fn function_used_before_its_definition() {
    refused(
        Kind::Deriv,
        "n: real\nF = ∫_0^1 p(x) dx\np(θ) = cos θ\n",
        (2, 11),
        &["'p(…)' is used before the document defines p"],
    );
}

#[test]
fn undefined_function_applied() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_0^1 F(b)\,db"),
        (2, 14),
        &[
            "'F(…)': F is applied like a function the document does not define",
            "define it first, F(x) = …, or write a product as F·(…)",
        ],
    );
}

#[test]
fn unknown_function() {
    refused(
        Kind::Deriv,
        "n: integer >= 0\nB = Gamma(n+1)\n",
        (2, 5),
        &[
            "unknown function 'Gamma'",
            "known: cos, sin, sqrt, exp, ln (and pow, exp2 in code)",
        ],
    );
}

#[test]
fn inverse_of_a_named_function() {
    // The letter is the one written, not a generic F; the position is the exponent `^{-1}`.
    refused(
        Kind::Markdown,
        &display(r"z = \cos\left(G^{-1}(u)\right)"),
        (2, 16),
        &[
            "'G^{-1}(…)' is an inverse function, outside the language",
            "write 1/G·(…) for the reciprocal",
        ],
    );
}

#[test]
fn inverse_trigonometric_function() {
    // The position is the exponent `^{-1}` that makes it the inverse.
    refused(
        Kind::Markdown,
        &display(r"E = \int_0^1 \cos^{-1} x \,dx"),
        (2, 18),
        &[
            "'cos^{-1}' is the inverse function (arccos), outside the language",
            "write 1/cos(…) for the reciprocal",
        ],
    );
}

#[test]
fn integral_over_the_whole_sphere() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_{S^2} \cos\theta \, d\omega"),
        (2, 10),
        &[
            "an integral over the whole sphere S² is outside the language",
            "the lobes integrate over the upper hemisphere: S²₊, H², Ω",
        ],
    );
}

#[test]
fn indefinite_integral() {
    // The position is where the bounds should stand.
    refused(
        Kind::Markdown,
        &display(r"E = \int \cos\theta \, d\theta"),
        (2, 10),
        &[
            "expected the bounds of the integral (∫_a^b)",
            "indefinite integrals are not checked",
        ],
    );
}

#[test]
fn bounds_naming_another_variable_than_the_differential() {
    refused(
        Kind::Markdown,
        &display(r"E = \int_{x=0}^{1} t\,dt"),
        (2, 23),
        &["the bounds name x but the differential is dt"],
    );
}

// ---- The document reader (src/derivation/document.rs) ----

#[test]
fn malformed_domain_comment() {
    let says = [
        "expected a header such as 'n: integer >= 0' or 'n: real > -1'",
        "found 'n: complex'",
    ];
    let tex = "% n: complex\n\\begin{equation}\nE = 1 = 1\n\\end{equation}\n";
    refused(Kind::Tex, tex, (1, 1), &says);
    let md = "<!-- n: complex -->\n$$\nE = 1 = 1\n$$\n";
    refused(Kind::Markdown, md, (1, 1), &says);
    refused(Kind::Deriv, "  n: complex\nE = 1 = 1\n", (1, 3), &says);
}

#[test]
fn environment_outside_the_language() {
    let f = parse(
        Kind::Markdown,
        &display(r"f(x) = \begin{cases} 1 & x > 0 \\ 0 & x \le 0 \end{cases}"),
    );
    assert_eq!(f.unread.len(), 1, "{:?}", f.unread);
    let u = &f.unread[0];
    assert_eq!((u.line, u.column), (2, 8));
    assert!(
        u.reason
            .contains(r"\begin{cases}: a definition by cases is outside the language"),
        "{}",
        u.reason
    );
    // The whole display is dropped, none of its rows misread as claims.
    assert!(f.claims.is_empty(), "{:?}", f.claims);
}

#[test]
fn unknown_environment() {
    refused(
        Kind::Markdown,
        "$$\n\\begin{empheq}{align}\nE &= 1\n\\end{empheq}\n$$\n",
        (2, 1),
        &[r"\begin{empheq}: an environment the reader does not know"],
    );
}

#[test]
fn mathml_markup() {
    refused(
        Kind::Markdown,
        "The energy is\n<math><mi>E</mi><mo>=</mo><mn>1</mn></math>\n",
        (2, 1),
        &[
            "MathML markup (<math>) is not read",
            "write the math in LaTeX",
        ],
    );
}

// ---- The file reader (src/derivation/file.rs) ----

#[test]
fn continuation_before_any_claim() {
    refused(
        Kind::Deriv,
        &deriv("= 2π/(n+1)"),
        (2, 1),
        &[
            "a continuation '= …' before any claim",
            "start with 'NAME = expression'",
        ],
    );
}

#[test]
fn no_derivation_found_in_plain_text() {
    refused(
        Kind::Deriv,
        "# notes on Phong, to be written\n",
        (0, 0),
        &[
            "no derivation found",
            "expected claims 'NAME = expression' followed by lines '= expression'",
        ],
    );
}

#[test]
fn no_derivation_found_in_latex() {
    refused(
        Kind::Tex,
        "\\section{Phong}\nThe lobe is $\\cos^n\\theta$.\n",
        (0, 0),
        &[
            "no derivation found",
            r"no display math (align, equation, \[ … \]) with an '='",
        ],
    );
}

#[test]
fn no_derivation_found_in_markdown() {
    refused(
        Kind::Markdown,
        "# Phong\n\nThe lobe is $\\cos^n\\theta$.\n",
        (0, 0),
        &[
            "no derivation found",
            r"no display math ($$ … $$, \[ … \], ```math) with an '='",
        ],
    );
}

#[test]
fn file_that_is_not_utf8() {
    let e = parse_document(b"n: real\nE = 1\n  = \xff\xfe\n", Kind::Deriv, None).unwrap_err();
    assert_eq!(e.line, 3);
    assert!(
        e.message
            .starts_with("the file is not valid UTF-8 (at byte 18)"),
        "{}",
        e.message
    );
}

#[test]
fn line_longer_than_accepted() {
    let src = format!("n: real\nE = {}1\n", "1+".repeat(MAX_LINE));
    let e = parse_document(src.as_bytes(), Kind::Deriv, None).unwrap_err();
    assert_eq!(e.line, 2);
    assert_eq!(
        e.message,
        format!(
            "line 2 has {} bytes; at most {MAX_LINE} are accepted",
            2 * MAX_LINE + 5
        )
    );
}

#[test]
fn file_larger_than_accepted() {
    let src = vec![b'#'; MAX_FILE + 1];
    let e = parse_document(&src, Kind::Deriv, None).unwrap_err();
    assert_eq!((e.line, e.column), (0, 0));
    assert_eq!(
        e.message,
        format!(
            "the file has {} bytes; at most {MAX_FILE} are accepted",
            MAX_FILE + 1
        )
    );
}

#[test]
fn notebook_that_is_not_json() {
    let e = parse_document(b"# Phong\n$$E = 1$$\n", Kind::Notebook, None).unwrap_err();
    assert!(
        e.message.starts_with("not a Jupyter notebook: "),
        "{}",
        e.message
    );
}

#[test]
fn notebook_without_cells() {
    let e = parse_document(br#"{"metadata": {}}"#, Kind::Notebook, None).unwrap_err();
    assert_eq!(e.message, "not a Jupyter notebook: no \"cells\" array");
}

// ---- The command line ----

#[test]
fn cli_lists_the_unread_display_and_skip_unreadable_passes() {
    let dir = std::env::temp_dir().join(format!("brdfnorm-refusals-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("phong.md");
    std::fs::write(
        &file,
        "# Phong\n\n$$\nI = \\int_0^{\\pi/4} \\tan\\theta \\, d\\theta\n$$\n\n\
         $$\nE = 2\\pi\\int_0^1 x^n\\,dx = \\frac{2\\pi}{n+1}\n$$\n",
    )
    .unwrap();
    let path = file.to_str().unwrap();
    let run = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
            .arg("check")
            .arg(path)
            .args(extra)
            .output()
            .expect("binary runs")
    };
    let o = run(&[]);
    let out = String::from_utf8(o.stdout).unwrap();
    assert_eq!(o.status.code(), Some(1), "{out}");
    assert!(
        out.contains(&format!(
            "{path}:4:20: error: not read: '\\tan': a function outside the language"
        )),
        "{out}"
    );
    assert!(out.contains("✓ proved for all n"), "{out}");
    assert!(out.contains("1 region not read"), "{out}");
    let o = run(&["--skip-unreadable"]);
    let out = String::from_utf8(o.stdout).unwrap();
    assert_eq!(o.status.code(), Some(0), "{out}");
    assert!(
        out.contains(&format!(
            "{path}:4:20: note: not read: '\\tan': a function outside the language"
        )),
        "{out}"
    );
    assert!(out.contains("1 region not read (skipped)"), "{out}");
    std::fs::remove_dir_all(&dir).ok();
}

// ---- Mended after the audit: names and places the first version got wrong ----

#[test]
fn a_refusal_inside_a_commands_argument_is_placed_where_it_stands() {
    // `\frac{1}{\tan\theta}`: the `\tan`, not the `\frac`.
    refused(
        Kind::Markdown,
        &display(r"E = \frac{1}{\tan\theta}"),
        (2, 14),
        &[r"'\tan'"],
    );
}

#[test]
fn sized_norm_and_angle_delimiters_are_named_as_written() {
    refused(
        Kind::Markdown,
        &display(r"E = \left\| x \right\|"),
        (2, 5),
        &[r"the delimiter '\left\|' (a norm) is outside the language"],
    );
    refused(
        Kind::Markdown,
        &display(r"E = \bigl< x \bigr>"),
        (2, 5),
        &[r"the delimiter '\bigl<' (an angle bracket) is outside the language"],
    );
}

#[test]
fn a_differential_inside_a_font_is_read() {
    let f = parse(
        Kind::Markdown,
        &display(r"E = \int_\Omega \cos\theta \, \mathrm{d\omega} = \pi"),
    );
    assert!(f.unread.is_empty(), "{:?}", f.unread);
    assert_eq!(f.claims[0].lines.len(), 2);
}

#[test]
fn a_square_root_as_a_bound_is_read_and_another_function_is_told_how() {
    // TeX takes `^\sqrt{3}` whole, and so does the reader (plain `^sqrt(3)` too).
    for src in [
        display(r"E = \int_0^\sqrt{3} x \, dx = \frac{3}{2}"),
        deriv("E = ∫_0^sqrt(3) x dx = 3/2"),
    ] {
        let kind = if src.starts_with("$$") {
            Kind::Markdown
        } else {
            Kind::Deriv
        };
        let f = parse(kind, &src);
        assert!(f.unread.is_empty(), "{:?}\n{src}", f.unread);
        assert_eq!(f.claims[0].lines.len(), 2, "{src}");
    }
    refused(
        Kind::Deriv,
        &deriv("F = ∫_0^cos(1) x dx = cos(1)^2/2"),
        (2, 9),
        &["'cos' in a bound", "put the bound in braces, ^{cos(…)}"],
    );
}

#[test]
fn prose_where_an_expression_is_expected() {
    // `\text{…}` right after `=` starts an annotation: the row has no right side, and the
    // refusal quotes the prose and says how a name in text is written.
    refused(
        Kind::Markdown,
        &display(r"L = \text{area} + 1"),
        (2, 5),
        &[
            "expected an expression after '='",
            r"'\text{area} + 1'",
            r"\mathrm{…}",
        ],
    );
}

#[test]
fn a_greek_name_that_may_be_a_product() {
    refused(
        Kind::Markdown,
        &display(r"E = \frac{1}{nu}"),
        (2, 14),
        &["'nu' is the product n u", r"write \nu for ν"],
    );
}
