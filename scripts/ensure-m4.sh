#!/usr/bin/env bash
# Sourced by ./brdfnorm and ./test.sh before cargo runs.
#
# rug's gmp-mpfr-sys builds GMP and MPFR from source, and GMP's configure needs m4, which a fresh
# machine lacks. As root we install it; otherwise we stop with the one command the user must run,
# rather than letting a C build fail deep inside cargo with a cryptic configure error.
#
# The built libraries are cached by gmp-mpfr-sys in $GMP_MPFR_SYS_CACHE (we pin its default, the
# user cache directory), so only the first build on a machine pays the several minutes it takes.

export GMP_MPFR_SYS_CACHE="${GMP_MPFR_SYS_CACHE-${XDG_CACHE_HOME:-$HOME/.cache}/gmp-mpfr-sys}"

if ! command -v m4 >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "brdfnorm: installing m4 (needed once to build GMP/MPFR from source)..." >&2
        export DEBIAN_FRONTEND=noninteractive
        if ! { apt-get install -y -qq m4 >/dev/null 2>&1 \
               || { apt-get update -qq >/dev/null 2>&1 && apt-get install -y -qq m4 >/dev/null 2>&1; }; }; then
            echo "brdfnorm: could not install m4 with apt-get; install it and run again" >&2
            exit 2
        fi
    else
        echo "brdfnorm: m4 is needed to build GMP/MPFR from source; run: sudo apt-get install -y m4" >&2
        exit 2
    fi
fi
