//! GMP's Zen kernels on the AMD processors GMP 6.3 does not recognise.
//!
//! GMP is built as a "fat" library: at first use it reads the processor's family from `cpuid`
//! and fills a table of function pointers (`__gmpn_cpuvec`, `struct cpuvec_t` in GMP's
//! `gmp-impl.h`) with the loops written for that processor. GMP 6.3.0, the version rug links,
//! knows AMD families 17h and 19h (Zen 1 to Zen 4) and gives them its `zen` loops; family 1Ah
//! (Zen 5, 2024) falls through to the generic x86-64 loops, and the basecase products and
//! squares to GMP's portable C. Those are correct but slow: the generic `addmul_1` uses `mul`
//! and a carry chain where the Zen loop uses `mulx` with two carry chains (`adcx`/`adox`).
//!
//! [`select`] makes on such a processor the choice GMP makes on Zen 4: the fifteen entries that
//! GMP's configure lists for its `x86_64/zen` directory, and that directory's five tuned
//! thresholds (its `gmp-mparam.h`). It does so only when every one of these holds:
//!
//! - the target is x86-64 Linux with 64-bit pointers (where the table's layout and symbol names
//!   are the ones below);
//! - the processor is AMD, family 1Ah or later, with BMI2 and ADX (the instructions the Zen
//!   loops use);
//! - the GMP linked is 6.3.0, by its headers and by the version string of the library itself;
//! - GMP's table, once initialised, holds exactly the generic entries and thresholds: had GMP
//!   recognised the processor, some would differ, and its choice would stand.
//!
//! The kernels compute the same integers (GMP's own test suite runs them on every Zen), so no
//! value changes, only the time; `tests/gmp_kernels.rs` checks products, squares, quotients,
//! shifts, bitwise operations and gcds against num-bigint, an independent implementation, and on
//! Zen 1 to 4 that GMP's own table holds the entries listed here. No crate offers this:
//! gmp-mpfr-sys builds GMP's release as it is, and the table is GMP's internal interface, which
//! is why every condition above is checked before one entry is written.

/// What [`select`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selection {
    /// GMP's Zen kernels and thresholds were installed.
    Zen,
    /// GMP's own choice stands, for this reason.
    Kept(Kept),
}

/// Why GMP's own choice of kernels stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kept {
    /// Not x86-64 Linux with 64-bit pointers.
    OtherTarget,
    /// Not an AMD processor of family 1Ah or later: GMP knows the processor or has no better
    /// loops for it.
    OtherProcessor,
    /// An AMD processor of family 1Ah or later without BMI2 or ADX.
    MissingInstructions,
    /// The GMP linked is not 6.3.0, whose table layout this module knows.
    OtherGmp,
    /// GMP's table does not hold the generic entries: GMP chose kernels of its own.
    GmpChose,
}

/// Which kernels GMP's table holds, as [`table`] reads it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Table {
    /// The generic x86-64 entries and the fat build's thresholds: what GMP 6.3.0 installs on a
    /// processor it does not recognise.
    Generic,
    /// The Zen entries and thresholds: what GMP installs on Zen 1 to 4, and [`select`] on
    /// Zen 5.
    Zen,
    /// Neither (another processor's kernels).
    Other,
}

/// Installs GMP's Zen kernels when the module's conditions hold (module docs), and says what it
/// did. Calling it again changes nothing and gives the same answer.
///
/// ```
/// use brdfnorm::numeric::gmp_kernels::{Selection, select};
/// // SAFETY: this doctest's process has no other thread using GMP.
/// let first = unsafe { select() };
/// assert_eq!(unsafe { select() }, first);
/// // Whatever was chosen, products are the same integers.
/// use rug::Integer;
/// let a = Integer::from(Integer::u_pow_u(3, 100_000));
/// assert_eq!(a.clone() * &a, Integer::from(Integer::u_pow_u(3, 200_000)));
/// ```
///
/// # Safety
///
/// No other thread may be using GMP (or MPFR) while it runs: it writes GMP's global table of
/// function pointers, which GMP reads without synchronisation. Call it at the start of `main`,
/// before any thread is started.
pub unsafe fn select() -> Selection {
    // SAFETY: the caller guarantees that no other thread uses GMP.
    unsafe { fat::select() }
}

/// Which kernels GMP's table holds now: `None` off x86-64 Linux with 64-bit pointers, and before
/// GMP has filled its table (its first operation does, or [`select`]). It reads the table GMP
/// reads, so that a caller (a test) can see GMP's own choice on Zen 1 to 4 agree with the
/// entries [`select`] writes.
///
/// ```
/// use brdfnorm::numeric::gmp_kernels::{Table, table};
/// let _ = rug::Integer::from(rug::Integer::u_pow_u(3, 5000)) * 7u32;
/// # #[cfg(all(target_arch = "x86_64", target_os = "linux", target_pointer_width = "64"))]
/// assert!(matches!(table(), Some(Table::Generic | Table::Zen | Table::Other)));
/// ```
pub fn table() -> Option<Table> {
    fat::table()
}

/// Off x86-64 Linux with 64-bit pointers GMP's table is not this module's to read or write.
#[cfg(not(all(
    target_arch = "x86_64",
    target_os = "linux",
    target_pointer_width = "64"
)))]
mod fat {
    use super::{Kept, Selection, Table};

    pub(super) unsafe fn select() -> Selection {
        Selection::Kept(Kept::OtherTarget)
    }

    pub(super) fn table() -> Option<Table> {
        None
    }
}

#[cfg(all(
    target_arch = "x86_64",
    target_os = "linux",
    target_pointer_width = "64"
))]
mod fat {
    use super::{Kept, Selection, Table};

    /// `struct cpuvec_t` of GMP 6.3.0 on x86-64: 37 function pointers, then 5 thresholds
    /// (`mp_size_t`), each one machine word.
    const WORDS: usize = 42;

    unsafe extern "C" {
        static mut __gmpn_cpuvec: [usize; WORDS];
        // GMP writes it (in `__gmpn_cpuvec_init`), hence `mut`.
        static mut __gmpn_cpuvec_initialized: std::ffi::c_int;
        fn __gmpn_cpuvec_init();
    }

    /// Declares GMP's generic and Zen entry points (only their addresses are used) and lists
    /// them with their index in `struct cpuvec_t`.
    macro_rules! entries {
        ($($index:literal $generic:ident $zen:ident;)*) => {
            unsafe extern "C" {
                $(fn $generic(); fn $zen();)*
            }
            /// (index, generic entry, Zen entry): what `CPUVEC_SETUP_zen` in GMP's fat.c
            /// writes over the generic table.
            fn entries() -> Vec<(usize, usize, usize)> {
                vec![$(($index, $generic as *const () as usize, $zen as *const () as usize),)*]
            }
        };
    }

    entries! {
        1 __gmpn_addlsh1_n_x86_64 __gmpn_addlsh1_n_zen;
        3 __gmpn_addmul_1_x86_64 __gmpn_addmul_1_zen;
        8 __gmpn_com_x86_64 __gmpn_com_zen;
        9 __gmpn_copyd_x86_64 __gmpn_copyd_zen;
        10 __gmpn_copyi_x86_64 __gmpn_copyi_zen;
        13 __gmpn_gcd_11_x86_64 __gmpn_gcd_11_zen;
        14 __gmpn_lshift_x86_64 __gmpn_lshift_zen;
        15 __gmpn_lshiftc_x86_64 __gmpn_lshiftc_zen;
        25 __gmpn_mul_1_x86_64 __gmpn_mul_1_zen;
        26 __gmpn_mul_basecase_fat __gmpn_mul_basecase_zen;
        27 __gmpn_mullo_basecase_fat __gmpn_mullo_basecase_zen;
        32 __gmpn_rshift_x86_64 __gmpn_rshift_zen;
        33 __gmpn_sqr_basecase_fat __gmpn_sqr_basecase_zen;
        35 __gmpn_sublsh1_n_x86_64 __gmpn_sublsh1_n_zen;
        36 __gmpn_submul_1_x86_64 __gmpn_submul_1_zen;
    }

    /// The thresholds after the pointers (toom22 and toom33 products, toom2 and toom3 squares,
    /// bmod_1 to mod_1): the fat build's defaults and the values tuned for Zen.
    const THRESHOLDS_GENERIC: [usize; 5] = [20, 130, 30, 200, 20];
    const THRESHOLDS_ZEN: [usize; 5] = [16, 107, 32, 114, 22];

    /// Vendor and family from `cpuid`, and whether BMI2 and ADX are there.
    fn processor() -> (bool, u32, bool) {
        use std::arch::x86_64::__cpuid;
        let v = __cpuid(0);
        let amd = [v.ebx, v.edx, v.ecx]
            .iter()
            .flat_map(|w| w.to_le_bytes())
            .eq(*b"AuthenticAMD");
        let eax = __cpuid(1).eax;
        let base = (eax >> 8) & 0xf;
        // The extended family counts only when the base family is Fh (AMD's and Intel's rule).
        let family = if base == 0xf {
            base + ((eax >> 20) & 0xff)
        } else {
            base
        };
        let instructions =
            std::is_x86_feature_detected!("bmi2") && std::is_x86_feature_detected!("adx");
        (amd, family, instructions)
    }

    pub(super) unsafe fn select() -> Selection {
        let (amd, family, instructions) = processor();
        if !amd || family < 0x1a {
            return Selection::Kept(Kept::OtherProcessor);
        }
        if !instructions {
            return Selection::Kept(Kept::MissingInstructions);
        }
        if !is_gmp_630() {
            return Selection::Kept(Kept::OtherGmp);
        }
        // SAFETY: GMP's own initialisation, which its first call would run anyway (only once:
        // a second run would undo an earlier selection); the caller guarantees that no other
        // thread reads the table meanwhile, and the table is 42 words in GMP 6.3.0 on x86-64
        // (checked above), so every index below is inside it.
        unsafe {
            if (&raw const __gmpn_cpuvec_initialized).read() == 0 {
                __gmpn_cpuvec_init();
            }
            let table = &raw mut __gmpn_cpuvec;
            let mut words = table.read();
            match classify(&words) {
                Table::Zen => return Selection::Zen,
                Table::Other => return Selection::Kept(Kept::GmpChose),
                Table::Generic => {}
            }
            for (i, _, zen) in entries() {
                words[i] = zen;
            }
            words[WORDS - 5..].copy_from_slice(&THRESHOLDS_ZEN);
            table.write(words);
        }
        Selection::Zen
    }

    /// GMP 6.3.0 by its headers (the layout compiled against) and by the library's version
    /// string (the code linked).
    fn is_gmp_630() -> bool {
        use gmp_mpfr_sys::gmp;
        let headers = (gmp::VERSION, gmp::VERSION_MINOR, gmp::VERSION_PATCHLEVEL) == (6, 3, 0);
        // SAFETY: `__gmp_version` is a constant NUL-terminated string in the library.
        let library = unsafe { std::ffi::CStr::from_ptr(gmp::version) };
        headers && library.to_bytes() == b"6.3.0"
    }

    /// Which kernels a table's words hold.
    fn classify(words: &[usize; WORDS]) -> Table {
        let entries = entries();
        let holds = |pick: fn(&(usize, usize, usize)) -> usize, thresholds: &[usize; 5]| {
            entries.iter().all(|e| words[e.0] == pick(e)) && words[WORDS - 5..] == *thresholds
        };
        if holds(|e| e.2, &THRESHOLDS_ZEN) {
            Table::Zen
        } else if holds(|e| e.1, &THRESHOLDS_GENERIC) {
            Table::Generic
        } else {
            Table::Other
        }
    }

    pub(super) fn table() -> Option<Table> {
        if !is_gmp_630() {
            return None;
        }
        // SAFETY: reads of the two statics GMP reads; [`super::select`]'s contract excludes a
        // write at the same time.
        unsafe {
            if (&raw const __gmpn_cpuvec_initialized).read() == 0 {
                return None;
            }
            Some(classify(&(&raw const __gmpn_cpuvec).read()))
        }
    }
}
