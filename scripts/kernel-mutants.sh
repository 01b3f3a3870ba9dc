#!/usr/bin/env bash
# Mutation run over the symbolic kernel, against the independent certificate checker: each mutant
# below changes one line of src/symbolic/. For each it reports whether the kernel's verdicts change
# — on the four built-in derivations (`derive --format json`) and on user chains of the corpus
# (`check --json`), against the unmutated build — whether the kernel's test suite kills it, and
# whether the checker (`certify` on the certificates the mutated kernel writes) rejects them; `refutes` counts the true steps the mutant
# marks false (a false ✗ — no certificate carries a refuted step, so that is the suite's to
# catch). The run fails if a mutant changes a verdict and neither the suite nor the checker
# catches it.
#
# Usage: scripts/kernel-mutants.sh        (a few minutes per mutant: builds and three test files)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
. scripts/ensure-m4.sh

# Four entries per mutant: file, the exact line to replace, its replacement, what it breaks.
MUTANTS=(
  'src/symbolic/expr.rs'
    '            sides.exclude(p);'
    '            let _ = p;'
    'a pole of a side is not excluded'
  'src/symbolic/expr.rs'
    '        sides.positive(&e);'
    '        let _ = &e;'
    'the convergence condition of ∫₀¹ tᵉ dt is dropped'
  'src/symbolic/expr.rs'
    '        let coef = Rational::from(&binom * sign) * (Rational::from(1) << (j + 1) as u32);'
    '        let coef = Rational::from(&binom * sign) * (Rational::from(1) << j as u32);'
    'the Jacobian dt = 2 du of t = 2u − 1 is lost'
  'src/symbolic/term.rs'
    '                    Atom::CosHalf => (Atom::HalfOnePlusT, e.scale(&Rational::from((1, 2)))),'
    '                    Atom::CosHalf => (Atom::HalfOnePlusT, e.clone()),'
    'cos(θ/2) = ((1+t)/2)^(1/2) loses its square root'
  'src/symbolic/term.rs'
    '            Atom::CosHalf => (Atom::HalfOnePlusCos, e.scale(&Rational::from((1, 2)))),'
    '            Atom::CosHalf => (Atom::HalfOnePlusCos, e.clone()),'
    'the half-angle identity loses its square root'
  'src/symbolic/term.rs'
    '                        Closed::int(2)'
    '                        Closed::int(1)'
    'the power rule for ((1+t)/2)ᵉ loses the factor 2'
  'src/symbolic/term.rs'
    '                    sides.nonzero(&e1);'
    '                    sides.nonzero(&e1.add_const(1));'
    'the power rule excludes the wrong exponent'
  'src/symbolic/constant.rs'
    '        self.num.mul(&o.den) == o.num.mul(&self.den)'
    '        self.num.mul(&o.den).terms().count() == o.num.mul(&self.den).terms().count()'
    'canonical forms compared by their number of terms only'
  'src/symbolic/substitution.rs'
    '                let sign = if cos_sub { -1 } else { 1 };'
    '                let sign = 1;'
    'w = cos ψ loses the sign of dw = −sin ψ dψ'
  'src/symbolic/substitution.rs'
    '    let coef = coef.mul(&Closed::rational(k0.clone().recip()));'
    '    let coef = coef.clone();'
    'ψ = k·v loses the factor of dv = dψ/k'
  'src/symbolic/substitution.rs'
    '    sides.nonzero(&t);'
    '    let _ = &t;'
    'a power integral does not exclude s = −1'
  'src/symbolic/substitution.rs'
    '                None => sides.positive(&t),'
    '                None => {}'
    'a power integral from z = 0 drops its convergence condition'
  'src/symbolic/substitution.rs'
    '    let diff = at(&p.z1, sides)?.sub(&at(&p.z0, sides)?);'
    '    let diff = at(&p.z1, sides)?;'
    'a power integral drops its lower bound'
)

# User chains that go through the reduction in any variable: x = cos θ, u = (1+t)/2, μ, the
# half angle, brackets.
chains=(examples/derivations/phong.deriv examples/derivations/blinn-phong-brdf.deriv
  tests/corpus/ok-blinn-phong-nocos-u.tex tests/corpus/ok-phong-blog.md
  tests/corpus/ok-phong-brdf-mu.md tests/corpus/ok-blinn-phong-brdf-halfangle.tex
  tests/corpus/ok-blinn-phong-factor-forms.tex tests/corpus/ok-lambert-why-pi.md)

backup="$(mktemp -d)"
current=""
# Put the file under mutation back from its copy (never from git: uncommitted work survives).
restore() { [ -n "$current" ] && cp "$backup/file" "$current"; current=""; }
trap 'restore; rm -rf "$backup"' EXIT

lobes=(phong phong-brdf blinn-phong-brdf blinn-phong)
bin() { "$(cargo metadata --format-version 1 --no-deps | sed -E 's/.*"target_directory":"([^"]*)".*/\1/')/release/brdfnorm" "$@"; }
verdicts() {
  cargo build --release --quiet 2>/dev/null || return 1
  for l in "${lobes[@]}"; do bin derive "$l" --format json --exact -4..=16 || true; done
  bin check "${chains[@]}" --json --seed 1 --n 0..=4 --digits 15 || true
}
certified() {
  local files=()
  for l in "${lobes[@]}"; do
    bin derive "$l" --exact 0..=0 --certificate "$backup/$l.json" >/dev/null 2>&1 || true
    [ -f "$backup/$l.json" ] && files+=("$backup/$l.json")
  done
  [ ${#files[@]} -eq ${#lobes[@]} ] || return 1
  rm -rf "$backup/chains"
  bin check "${chains[@]}" --seed 1 --n 0..=4 --digits 15 --certificate "$backup/chains" >/dev/null 2>&1 || true
  bin certify "${files[@]}" "$backup"/chains/*.json >/dev/null 2>&1
}

verdicts > "$backup/baseline"
count=$((${#MUTANTS[@]} / 4)) changed=0 by_suite=0 by_checker=0 missed=0
printf '%-9s %-8s %-8s %-8s %s\n' verdicts refutes suite checker mutant
for ((i = 0; i < ${#MUTANTS[@]}; i += 4)); do
  file=${MUTANTS[i]} from=${MUTANTS[i + 1]} to=${MUTANTS[i + 2]} what=${MUTANTS[i + 3]}
  grep -qxF -- "$from" "$file" || { echo "kernel-mutants: line not found in $file: $from" >&2; exit 2; }
  cp "$file" "$backup/file"
  current="$file"
  FROM="$from" TO="$to" perl -0pi -e 's/^\Q$ENV{FROM}\E$/$ENV{TO}/m' "$file"
  grep -qxF -- "$to" "$file" || { echo "kernel-mutants: mutant not applied in $file: $to" >&2; exit 2; }
  rm -f "$backup"/*.json
  if ! verdicts > "$backup/mutant"; then
    printf '%-9s %-8s %-8s %-8s %s\n' '-' '-' '-' '-' "$what (does not build)"
    restore
    continue
  fi
  v=same s=survived c=accepted
  # Steps the mutant refutes: true steps marked false (a false ✗, which no certificate carries).
  x=$(grep -cE '"holds": false|"verdict": "false"' "$backup/mutant" || true)
  cmp -s "$backup/baseline" "$backup/mutant" || { v=changed; changed=$((changed + 1)); }
  if ! cargo test --release --quiet --test derivations --test symbolic_algebra --test typeset_round_trip --test check_regressions >/dev/null 2>&1; then
    s=killed; by_suite=$((by_suite + 1))
  fi
  if ! certified; then c=rejected; by_checker=$((by_checker + 1)); fi
  # A changed verdict that the suite lets through and the checker accepts may be a false ✓.
  if [ "$v" = changed ] && [ "$s" = survived ] && [ "$c" = accepted ]; then
    missed=$((missed + 1))
  fi
  printf '%-9s %-8s %-8s %-8s %s\n' "$v" "$x" "$s" "$c" "$what"
  restore
done
echo "kernel-mutants: $count mutants, $changed change a verdict, $by_suite killed by the suite, $by_checker rejected by the checker, $missed changed and caught by neither"
[ "$missed" -eq 0 ]
