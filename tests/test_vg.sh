#!/usr/bin/env bash
# hopf vg on the coarse grid, light case, M = 0.5 (issue 20's V-g acceptance):
#  - the pitch-like mode's damping crosses zero at the direct Hopf point's Ubar (1e-4 relative, by the
#    cubic interpolation of a 20-value Ubar list), and its frequency there is the Hopf omega (1e-4);
#  - at three Ubar values (g -0.27, -0.07, +0.16) the damping and frequency equal the time-marching
#    matrix-pencil fit of `hopf march` (dt 0.0625) within 3% and 0.5%;
#  - the modes keep their identity (eigenvector overlap between neighbouring Ubar values above 0.99);
#  - sweep --vg writes one diagram per point; bad --ubar / --modes values end with exit 2;
#  - l1: the cubic spring's share does not depend on the step, the switched flux's l1 is flagged, sweep
#    --lyapunov reports it per point, and a hardening spring's limit cycle has the predicted amplitude.
set -u
hopf=$1; root=$2; mpiexec=${MPIEXEC:-mpiexec}
source "$(dirname "$0")/harness.sh"
case=$root/cases/naca0012_light.toml
run() { "$mpiexec" -n 2 "$hopf" "$@" >>"$work/log" 2>&1; }
py() { python3 -c "$@"; }

run point "$case" --level coarse --out "$work/point" && ok || bad "hopf point failed"
run vg "$case" --level coarse --ubar 1.5:1.975:20 --out "$work/vg" && ok || bad "hopf vg failed (log: $(tail -3 "$work/log"))"
py "
import json, sys
p = json.load(open('$work/point/summary.json')); v = json.load(open('$work/vg/summary.json'))
on = [c for c in v['crossings'] if c['destabilising']]
if len(on) != 1 or on[0]['mode'] != 2: sys.exit('expected one onset, of mode 2: %s' % v['crossings'])
du = abs(on[0]['ubar'] - p['ubar']) / p['ubar']; dw = abs(on[0]['omega'] - p['omega']) / p['omega']
print('  V-g crossing Ubar %.8f omega %.8f, Hopf point %.8f %.8f: relative %.1e, %.1e' % (on[0]['ubar'], on[0]['omega'], p['ubar'], p['omega'], du, dw))
if du > 1e-4 or dw > 1e-4: sys.exit('crossing differs from the Hopf point')
if v['min_overlap'] < 0.99: sys.exit('eigenvector overlap %g' % v['min_overlap'])
" && ok || bad "V-g crossing vs the Hopf point"

for u in 1.5 1.6 1.75; do
  run march "$case" --level coarse --ubar $u --dt 0.0625 --out "$work/m$u" || { bad "hopf march at $u failed"; continue; }
  py "
import csv, json, sys
row = [r for r in csv.DictReader(open('$work/vg/vg.csv')) if r['mode'] == '2' and abs(float(r['ubar']) - $u) < 1e-12][0]
re, im = float(row['real']), float(row['imag'])
m = json.load(open('$work/m$u/summary.json'))
g_e, g_m = 2 * re / im, 2 * m['growth_rate'] / m['frequency']
dg, dw = abs(g_m - g_e) / abs(g_e), abs(m['frequency'] - im) / im
print('  Ubar $u: damping %+.5f (eigenvalue) %+.5f (march), %.2f%%; frequency %.6f %.6f, %.3f%%' % (g_e, g_m, 100 * dg, im, m['frequency'], 100 * dw))
if dg > 0.03 or dw > 0.005: sys.exit('V-g and time marching differ')
" && ok || bad "V-g vs time marching at Ubar $u"
done

run sweep "$case" --level coarse --mach 0.5 --vg 0.9:1.1:5 --out "$work/sweep" && ok || bad "sweep --vg failed"
[ "$(wc -l <"$work/sweep/vg_M0.5000.csv")" -eq 11 ] && ok || bad "sweep --vg: vg_M0.5000.csv should hold 5 Ubar x 2 modes"

# the first Lyapunov coefficient: the cubic pitch spring's share of l1 does not depend on the difference
# step (the aerodynamic part does: docs/validation.md s10)
for k in 0 20; do for h in 0.01 0.001; do
  sed "s/^mu_s = 10.0 .*/mu_s = 10.0\nk_alpha3 = $k/; s/^residual_drop = 8.0 .*/residual_drop = 8.0\nlyapunov_step = $h/" "$case" >"$work/k$k.h$h.toml"
  run point "$work/k$k.h$h.toml" --level coarse --lyapunov --out "$work/l1_${k}_${h}" --overwrite || bad "hopf point k_alpha3 $k step $h failed"
  cp "$work/l1_${k}_${h}/summary.json" "$work/l1.k$k.h$h.json"
done; done
py "
import json, sys
l = {(k, h): json.load(open('$work/l1.k%s.h%s.json' % (k, h)))['lyapunov_l1'] for k in ('0', '20') for h in ('0.01', '0.001')}
d1, d2 = l[('20', '0.01')] - l[('0', '0.01')], l[('20', '0.001')] - l[('0', '0.001')]
print('  cubic spring share of l1: %.6e (step 1e-2), %.6e (step 1e-3)' % (d1, d2))
if not (d1 < 0 and abs(d1 - d2) < 1e-3 * abs(d1)): sys.exit('the cubic share depends on the step')
c = json.load(open('$work/l1.k0.h0.001.json'))
print('  switched contact path: l1 %.4e, %.4e at 3 steps: %s' % (c['lyapunov_l1'], c['lyapunov_l1_triple_step'], c['criticality']))
if c['criticality'] != 'undetermined': sys.exit('the step-dependent l1 of the switched flux is not flagged')
" && ok || bad "l1: cubic spring share"

# sweep --lyapunov (contact path blended, so that l1 exists): the criticality columns, keys and panel,
# the first point's l1 equal to hopf point's; a restart without --lyapunov is refused
sed "s/^mu_s = 10.0 .*/mu_s = 10.0\nk_alpha3 = 20/; s/^max_steps = 300/max_steps = 300\ncontact_band = 0.05/" "$case" >"$work/band.toml"
run point "$work/band.toml" --level coarse --lyapunov --out "$work/band_point" || bad "hopf point --lyapunov (band) failed"
run sweep "$work/band.toml" --level coarse --mach 0.5,0.55 --lyapunov --out "$work/l1sweep" || bad "sweep --lyapunov failed"
py "
import csv, json, sys
p = json.load(open('$work/band_point/summary.json'))
rows = list(csv.DictReader(open('$work/l1sweep/boundary.csv')))
pts = json.load(open('$work/l1sweep/summary.json'))['points']
print('  sweep l1: ' + ', '.join('M %s %s %s' % (r['mach'], r['lyapunov_l1'], r['criticality']) for r in rows) + '; point l1 %.10e' % p['lyapunov_l1'])
if len(rows) != 2 or any(r['criticality'] != 'supercritical' for r in rows): sys.exit('expected two supercritical points')
if abs(float(rows[0]['lyapunov_l1']) / p['lyapunov_l1'] - 1) > 1e-6: sys.exit('the sweep l1 differs from hopf point')
if abs(float(rows[0]['lco_pitch_amplitude_coefficient']) / p['lco_pitch_amplitude_coefficient'] - 1) > 1e-6: sys.exit('amplitude')
if not all('lyapunov_l1' in q and q['criticality'] == 'supercritical' and q['dreal_dubar'] > 0 for q in pts): sys.exit('summary keys')
" && ok || bad "sweep --lyapunov: boundary.csv and summary.json"
# the supercritical limit cycle (k_alpha3 = 80) by marching at 1.02 Ubar* against the first-order
# prediction A^2 = (pitch coefficient)^2 (Ubar - Ubar*) (docs/validation.md s10: -4.1% at 40 cycles)
sed "s/^k_alpha3 = 20/k_alpha3 = 80/" "$work/band.toml" >"$work/k80.toml"
run point "$work/k80.toml" --level coarse --lyapunov --out "$work/k80_point" || bad "hopf point --lyapunov (k_alpha3 80) failed"
read -r u0 start < <(py "
import json, math
p = json.load(open('$work/k80_point/summary.json'))
print('%.10f %.6f' % (1.02 * p['ubar'], math.degrees(p['lco_pitch_amplitude_coefficient']) * math.sqrt(0.02 * p['ubar']) / 0.75))")
printf '\n[march]\npitch_deg = %s\n' "$start" >>"$work/k80.toml"
run march "$work/k80.toml" --level coarse --ubar "$u0" --cycles 20 --out "$work/k80_march" || bad "hopf march k_alpha3 80 failed"
py "
import json, math, sys
p = json.load(open('$work/k80_point/summary.json')); m = json.load(open('$work/k80_march/summary.json'))
pred = math.degrees(p['lco_pitch_amplitude_coefficient']) ** 2
got = m['pitch_amplitude_deg'] ** 2 / (0.02 * p['ubar'])
print('  k_alpha3 80 at 1.02 Ubar*: %s cycle of %.4f deg, A^2 / (Ubar - Ubar*) %.2f deg^2, predicted %.2f (%+.1f%%)' % (m['settling'], m['pitch_amplitude_deg'], got, pred, 100 * (got / pred - 1)))
if p['criticality'] != 'supercritical' or m['settling'] != 'settled' or abs(got / pred - 1) > 0.15: sys.exit('limit cycle vs l1')
" && ok || bad "the limit cycle's amplitude against l1"
"$mpiexec" -n 1 "$hopf" sweep "$work/band.toml" --level coarse --mach 0.5,0.55,0.6 --restart --out "$work/l1sweep" >"$work/re.log" 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "sweep.lyapunov there is 'true', here 'false'" "$work/re.log" && ok || bad "restart without --lyapunov: exit $rc, $(tail -2 "$work/re.log")"

for args in "--ubar 1.5:1.5:3" "--ubar 1.5:1.8" "--ubar -1:2:3" "--ubar 1:2:1" "--ubar 1:nan:4" "--ubar 1.5:1.8:4 --modes 0"; do
  "$mpiexec" -n 1 "$hopf" vg "$case" --level vcoarse $args --out "$work/bad" >"$work/bad.log" 2>&1
  rc=$?
  if [ $rc -eq 2 ] && grep -q "command line: --" "$work/bad.log"; then ok; else bad "vg $args: exit $rc, $(cat "$work/bad.log")"; fi
done
[ ! -e "$work/bad" ] && ok || bad "a refused vg created its output folder"
finish
