#!/usr/bin/env bash
# Mutation check of the rounding decision, the enclosures (intervals, balls with their radius
# arithmetic, complex disks, enclosed nodes and the certified quadrature), the certificate checker and the interval route's prover and checker: each mutant
# below weakens one line of the source; the tests named must fail on every one. The tree is restored after each mutant (and on exit), so the
# check never leaves a mutated file behind.
#
# Usage: scripts/mutation-check.sh [PATTERN]   (about a minute per mutant: one incremental build
# each; with PATTERN, only the mutants of files whose path contains it, e.g. `albedo/`)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
. scripts/ensure-m4.sh

# Four entries per mutant: file, the exact line to replace, its replacement, the tests that must
# catch it.
MUTANTS=(
  'src/numeric/ziv_rounding.rs'
    '        let hi = self.round_end(a.hi())?;'
    '        let hi = self.round_end(a.lo())?;'
    'hard_to_round'
  'src/numeric/ziv_rounding.rs'
    '        (lo == hi).then_some(lo)'
    '        Some(lo)'
    'hard_to_round'
  'src/numeric/ziv_rounding.rs'
    '        prec = need.max(prec.saturating_mul(2)).min(max);'
    '        prec = prec.min(max);'
    'hard_to_round digits'
  'src/numeric/interval.rs'
    '                lo: rounded(p, &self.lo * &o.lo, Round::Down),'
    '                lo: rounded(p, &self.lo * &o.lo, Round::Up),'
    'enclosure'
  'src/numeric/interval.rs'
    '                hi: rounded(p, &self.hi / &o.lo, Round::Up),'
    '                hi: rounded(p, &self.hi / &o.lo, Round::Down),'
    'enclosure'
  'src/numeric/interval.rs'
    '            hi: rounded(p, &self.hi + &o.hi, Round::Up),'
    '            hi: rounded(p, &self.hi + &o.hi, Round::Nearest),'
    'enclosure'
  'src/numeric/interval.rs'
    '        lo.next_down();'
    '        lo.next_up();'
    'enclosure'
  'src/numeric/interval.rs'
    '            lo: rounded(p, self.hi.cos_ref(), Round::Down),'
    '            lo: rounded(p, self.hi.cos_ref(), Round::Up),'
    'enclosure'
  'src/numeric/interval.rs'
    '        self.corners(y, p, |a, b, r| rounded(p, a.pow(b), r))'
    '        self.corners(y, p, |a, b, _| rounded(p, a.pow(b), Round::Nearest))'
    'enclosure'
  'src/numeric/interval.rs'
    '            hi: rounded(prec, &self.hi, Round::Up),'
    '            hi: rounded(prec, &self.hi, Round::Nearest),'
    'enclosure'
  'src/numeric/interval.rs'
    '        let up = rounded(64, &self.hi - &m, Round::Up);'
    '        let up = rounded(64, &self.hi - &m, Round::Down);'
    'enclosure'
  'src/numeric/interval.rs'
    '            hi: rounded(prec, v + &err, Round::Up),'
    '            hi: rounded(prec, v.clone(), Round::Up),'
    'digits'
  'src/certificate/integrand.rs'
    '            if e.natural().is_none() && !b.positive_between(lo, hi) {'
    '            if e.natural().is_none() && b.positive_between(lo, hi) && false {'
    'certificate'
  'src/certificate/integrand.rs'
    '            let (mut v, pw) = canonical_monomial(c, pw);'
    '            let (mut v, pw) = (c.clone(), pw.clone());'
    'certificate'
  'src/certificate/integrand.rs'
    '            *c = c.mul(&two_pow(&q(-1), &h));'
    '            *c = c.clone();'
    'certificate'
  'src/certificate/verify.rs'
    '            if !u.monotone_between(&b[0], &b[1]) {'
    '            if !u.monotone_between(&b[0], &b[1]) && false {'
    'certificate'
  'src/certificate/verify.rs'
    '                if claim.lower.as_ref().is_none_or(|l| root > *l) {'
    '                if claim.lower.as_ref().is_none_or(|l| root > *l) && false {'
    'certificate'
  'src/certificate/verify.rs'
    '    if !lhs.same(&rhs) {'
    '    if !lhs.same(&rhs) && false {'
    'certificate'
  'src/albedo/box_check.rs'
    '            if *own.lo() <= 0 {'
    '            if *own.lo() <= 0 && false {'
    'peak_boxes'
  'src/albedo/box_check.rs'
    '            if lo > *own.hi() || hi < *own.lo() {'
    '            if lo > *own.hi() && false {'
    'peak_boxes'
  'src/albedo/box_check.rs'
    '        if a0 != at || a1 <= a0 || a1 > 90 {'
    '        if a1 <= a0 || a1 > 90 {'
    'peak_boxes'
  'src/albedo/box_check.rs'
    '            if n0 != n_at || n1 < n0 || (n1 == n0 && a != b) || n1 > b {'
    '            if n1 < n0 || (n1 == n0 && a != b) || n1 > b {'
    'peak_boxes'
  'src/albedo/box_check.rs'
    '        let low = if *g.lo() >= 0 { &at1 } else { &at0 };'
    '        let low = &at1;'
    'peak_boxes'
  'src/albedo/branch_and_bound.rs'
    '            let w = if (*end >= zero) != up {'
    '            let w = if !up {'
    'peak_boxes'
  'src/numeric/mag.rs'
    '            ((m >> s) as u64 + u64::from(up && lost), e + i64::from(s))'
    '            ((m >> s) as u64, e + i64::from(s))'
    'ball'
  'src/numeric/ball.rs'
    '        Some(e) => Mag::pow2(i64::from(e) - i64::from(v.prec()) - 1),'
    '        Some(_) => Mag::ZERO,'
    'ball enclosure'
  'src/numeric/ball.rs'
    '            .add(&b.mul(&self.rad))'
    '            .add(&Mag::ZERO)'
    'ball'
  'src/numeric/ball.rs'
    '            num.div(&b_lo.mul_lower(&gap)).add(&err)'
    '            num.div(&b_lo.mul(&b_lo)).add(&err)'
    'ball'
  'src/numeric/ball.rs'
    '            .div(&lower.sqrt_lower().mul_lower(&Mag::from_u64(2)));'
    '            .div(&lower.sqrt_lower().mul_lower(&Mag::from_u64(4)));'
    'ball'
  'src/numeric/ball.rs'
    '        let rad = e_m.mul(&self.rad.expm1()).add(&err);'
    '        let rad = e_m.mul(&self.rad).add(&err);'
    'ball'
  'src/numeric/ball.rs'
    '        Ball::new(mid, self.rad.div(&lower).add(&err))'
    '        Ball::new(mid, self.rad.div(&Mag::from_float_lower(&self.mid)).add(&err))'
    'ball'
  'src/numeric/ball.rs'
    '        Ball::new(mid, self.rad.mul(&Mag::from_float(c)).add(&err))'
    '        Ball::new(mid, err)'
    'enclosed_nodes'
  'src/numeric/ball.rs'
    '        let rad = Mag::from_u64(u64::from(k))'
    '        let rad = Mag::from_u64(1)'
    'ball enclosed_nodes'
  'src/numeric/quadrature/orthopoly.rs'
    '                let d = d_at.add(&curvature.mul(&n.sub(&at)));'
    '                let d = d_at.clone();'
    'enclosed_nodes'
  'src/numeric/quadrature/orthopoly.rs'
    '            .is_none_or(|e| e > exp.saturating_sub(prec as i32 / 2))'
    '            .is_none_or(|e| e > exp)'
    'enclosed_nodes'
  'src/numeric/quadrature/orthopoly.rs'
    '            let term = y_j.mul_exact(c);'
    '            let term = Ball::exact(y_j.mid()).mul_exact(c);'
    'enclosed_nodes'
  'src/numeric/complex_ball.rs'
    '            .add(&abs_up(&o.mid).mul(&self.rad))'
    '            .add(&Mag::ZERO)'
    'certified_quadrature'
  'src/numeric/complex_ball.rs'
    '        let slope = Mag::from_u64(1).div(&lower.sqrt_lower().mul_lower(&Mag::from_u64(2)));'
    '        let slope = Mag::from_u64(1).div(&lower.sqrt_lower().mul_lower(&Mag::from_u64(8)));'
    'certified_quadrature'
  'src/numeric/complex_ball.rs'
    '        re_right || Mag::from_float_lower(self.mid.imag()) > self.rad'
    '        true'
    'certified_quadrature'
  'src/numeric/complex_ball.rs'
    '        Mag::from_u64(1).add(&y.expm1().mul(&Mag::pow2(-1)))'
    '        Mag::from_u64(1)'
    'certified_quadrature'
  'src/numeric/complex_ball.rs'
    '        let slope = Mag::from_u64(1).div(&lower);'
    '        let slope = Mag::from_u64(1).div(&lower.mul(&Mag::from_u64(4)));'
    'certified_quadrature'
  'src/numeric/complex_ball.rs'
    '        CBall::from_parts(mid, e_m.mul(&self.rad.expm1()).add(&err))'
    '        CBall::from_parts(mid, e_m.mul(&self.rad).add(&err))'
    'certified_quadrature'
  'src/numeric/quadrature/gauss_legendre_mp.rs'
    '            if whole_panel <= share {'
    '            if true {'
    'certified_quadrature'
  'src/albedo/blinn.rs'
    '            (half.cos(), half.sin())'
    '            (half.sin(), half.cos())'
    'albedo'
  'src/numeric/decimal.rs'
    '        inside.min(t + Integer::from(&half / 10u32))'
    '        inside'
    'ball hard_to_round digits'
  'src/numeric/decimal.rs'
    '        let inside = Integer::from(&half - &t) - 1u32;'
    '        let inside = Integer::from(&half - &t);'
    'ball hard_to_round digits'
  'src/numeric/decimal.rs'
    '    let limit = Mag::from_float_lower(&Float::with_val_round(64, dist, Round::Down).0);'
    '    let limit = Mag::from_float_lower(&Float::with_val_round(64, dist, Round::Down).0).mul(&Mag::pow2(9));'
    'ball hard_to_round digits'
  'src/numeric/decimal.rs'
    '    out.push_str(&"0".repeat(h - lo.len()));'
    '    out.push_str(&"0".repeat(h.saturating_sub(lo.len() + 1)));'
    'digits'
  'src/numeric/decimal.rs'
    '        || ((frac * pow(h)) >> s).to_string_radix(10),'
    '        || ((frac * pow(h)) >> (s + 1)).to_string_radix(10),'
    'digits'
  'src/numeric/ball.rs'
    '            Mag::pow2(shift)'
    '            Mag::ZERO'
    'ball'
  'src/numeric/pi.rs'
    '                let e = a[i].1.min(b[j].1);'
    '                let e = a[i].1.max(b[j].1);'
    'pi'
)

backup="$(mktemp -d)"
current=""
# Put the file under mutation back from its copy (never from git: uncommitted work survives).
restore() { [ -n "$current" ] && cp "$backup/file" "$current"; current=""; }
trap 'restore; rm -rf "$backup"' EXIT

survived=0
count=$((${#MUTANTS[@]} / 4))
for ((i = 0; i < ${#MUTANTS[@]}; i += 4)); do
  file=${MUTANTS[i]} from=${MUTANTS[i + 1]} to=${MUTANTS[i + 2]} tests=${MUTANTS[i + 3]}
  if [ -n "${1:-}" ] && [[ "$file" != *"$1"* ]]; then
    count=$((count - 1))
    continue
  fi
  grep -qxF -- "$from" "$file" || { echo "mutation-check: line not found in $file: $from" >&2; exit 2; }
  cp "$file" "$backup/file"
  current="$file"
  FROM="$from" TO="$to" perl -0pi -e 's/^\Q$ENV{FROM}\E$/$ENV{TO}/m' "$file"
  grep -qxF -- "$to" "$file" || { echo "mutation-check: mutant not applied in $file: $to" >&2; exit 2; }
  args=()
  for t in $tests; do args+=(--test "$t"); done
  if cargo test --release --quiet "${args[@]}" >/dev/null 2>&1; then
    echo "SURVIVED  $file: $to"
    survived=$((survived + 1))
  else
    echo "killed    $file: $to"
  fi
  restore
done
# The last build was of a mutant: build the restored tree, so no stale binary is left behind.
cargo build --release --quiet >/dev/null 2>&1 || true
echo "mutation-check: $survived of $count mutants survived"
[ "$survived" -eq 0 ]
