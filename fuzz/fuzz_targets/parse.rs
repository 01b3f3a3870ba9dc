//! The `.deriv` parser and the lowering into the kernel's class must accept or reject any bytes
//! without panicking. Run: `RUSTC_BOOTSTRAP=1 cargo fuzz run parse -- -max_total_time=600`.
#![no_main]

use brdfnorm::derivation::file::parse_file;
use brdfnorm::derivation::lower::{Names, lower};
use brdfnorm::derivation::syntax::parse_expr;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(f) = parse_file(data) {
        let names = Names::new();
        for c in &f.claims {
            for l in &c.lines {
                // Printing must parse back to the same tree, and lowering must not panic.
                let again = parse_expr(&l.ast.to_string());
                assert_eq!(again.as_ref().ok(), Some(&l.ast), "round trip of {}", l.ast);
                let _ = lower(&l.ast, &names);
            }
        }
    }
});
