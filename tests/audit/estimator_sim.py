#!/usr/bin/env python3
"""Replays the four-grid estimator of lib/estimate.c (richardson()) on raw
level values q(n), q(n/2), q(n/4), q(n/8) from tests/audit/ref mode=solve
on the run's own graded grid and domain, against a reference (Richardson
of raw solves 4x..32x finer, as audit.py), and compares rule variants:

  cur   : the rule of estimate.c (4 levels, geometric branch when both raw
          pairs look second order and |e2| >= 4 |e1|)
  sign  : cur, but the geometric branch only when e1 and e2 have the same
          sign (R(n) converging monotonically); otherwise 1.25 max(|e1|,
          |e2| / cap)
  floor : sign, and for the values and places read at a discrete
          extremum or crossing (the cap-4 quantities) no less than
          1.25 |e1| in the four-grid branch (their R(n) need not keep
          the ratio the coarser levels showed)

usage: estimator_sim.py [--ns ...] 'name|ref args|n|xmin|xmax' ...
"""
import sys, math, subprocess, os
HERE = os.path.dirname(os.path.abspath(__file__))
REF = os.path.join(HERE, 'ref')
PLACES = {'x_h_min', 'x_p_max', 'outlet_offset', 'inlet_width'}
CAP4 = PLACES | {'h_min', 'p_max'}
Q = ['c', 'A', 'B', 'E', 'h_min', 'x_h_min', 'h0', 'p_max', 'x_p_max',
     'outlet_offset', 'inlet_width', 'Omega']


def raw(args):
    out = subprocess.run([REF, 'mode=solve'] + args, capture_output=True, text=True).stdout
    d = {}
    for l in out.splitlines()[1:]:
        w = l.split()
        d[w[0]] = float(w[1])
    return d


def asym(d, dc):
    if d == 0 or dc == 0 or d * dc < 0:
        return False
    o = math.log2(abs(dc / d))
    return 1.6 < o < 3.5


def est(q, cap, place, sign_rule, floor=False):
    d01 = q[0] - q[1]; d12 = q[1] - q[2]; d23 = q[2] - q[3]
    order = math.log2(abs(d12 / d01)) if d01 and d12 and d01 * d12 > 0 else 0
    if asym(d01, d12) and asym(d12, d23):
        e1 = (4 * d01 - d12) / 3; e2 = (4 * d12 - d23) / 3
        if abs(e2) >= 4 * abs(e1) and not (sign_rule and e1 * e2 < 0):
            r = abs(e2 / e1) if e1 != 0 and abs(e2) <= 16 * abs(e1) else math.inf
            bar = 1.25 * (abs(e1) / (min(r, cap) - 1) if math.isfinite(r) else max(abs(e1), abs(e2) / cap))
            if floor:
                bar = max(bar, 1.25 * abs(e1))
            return q[0] + d01 / 3, bar
        if sign_rule and abs(e2) >= 4 * abs(e1):
            return q[0] + d01 / 3, 1.25 * max(abs(e1), abs(e2) / cap)
    if 1.6 < order < 2.6:
        bar = abs(4 * d01 - d12) / 3
        if place:
            bar = max(bar, abs(d01) / 3)
        return q[0] + d01 / 3, bar
    return q[0], max(abs(d01), 0.5 * abs(d12))


def main():
    a = sys.argv[1:]
    ns = [8192, 16384, 32768, 65536]
    if a and a[0] == '--ns':
        ns = [int(x) for x in a[1].split(',')]; a = a[2:]
    tot = {'cur': [0, 0], 'sign': [0, 0], 'floor': [0, 0]}
    ratios = {'cur': [], 'sign': [], 'floor': []}
    for c in a:
        name, rargs, n, x0, x1 = c.split('|')
        rargs = rargs.split(); n = int(n)
        dom = ['xmin=' + x0, 'xmax=' + x1]
        lev = [raw(rargs + dom + ['n=%d' % (n >> k)]) for k in range(4)]
        fine = [raw(rargs + dom + ['n=%d' % m]) for m in ns[-2:]]
        print('== %s (n %d)' % (name, n))
        for qn in Q:
            q = [l.get(qn) for l in lev]
            f = [l.get(qn) for l in fine]
            if None in q or None in f or any(math.isnan(x) for x in q + f):
                continue
            ref = f[1] + (f[1] - f[0]) / 3
            acc = abs(f[1] - f[0]) / 21  # R(fine)'s change / 7 (ratio 8)
            line = '%-14s' % qn
            for rule in ('cur', 'sign', 'floor'):
                v, b = est(q, 4.0 if qn in CAP4 else 8.0, qn in PLACES, rule != 'cur',
                           rule == 'floor' and qn in CAP4)
                b += 1e-13 * abs(q[0])
                err = abs(v - ref)
                if err > acc:
                    tot[rule][1] += 1
                    tot[rule][0] += err <= b
                    ratios[rule].append(b / err if err else math.inf)
                line += ' %s: bar %.2e err %.2e %s' % (rule, b, err, 'MISS' if err > b and err > acc else '    ')
            print(line)
        sys.stdout.flush()
    for rule in tot:
        r = sorted(ratios[rule])
        print('%s: covered %d of %d resolved values; bar/err median %.2f, min %.2f' % (
            rule, tot[rule][0], tot[rule][1], r[len(r) // 2] if r else 0, r[0] if r else 0))


if __name__ == '__main__':
    main()
