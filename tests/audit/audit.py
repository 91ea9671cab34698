#!/usr/bin/env python3
"""Error-bar coverage audit (doc/audit.md).

For each case: the default command-line run (JSON: values and bars), then
an independent reference: raw single solves (tests/audit/ref, mode=solve:
no estimate of the tool) on graded grids of 1024..8192 intervals over a
domain 4x the run's, Richardson-extrapolated here (order 2), plus the two
finest grids on the run's own domain, extrapolated alike (their difference
dom_chg is the truncation the run's domain term must cover).  Prints value, bar, |value - ref|, ratio and the reference's
own accuracy (the change of the extrapolation between the last two levels
plus one third of the domain change, the k = 1 bound of an X^-k decay).

usage: audit.py [--ns 1024,2048,4096,8192] [--dom 4] CASE...
  a CASE is 'name|cli args|ref args', e.g.
  'thick-0.5|--lambda 0.5|L=0.5'
"""
import json, subprocess, sys, os, math

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.path.join(HERE, '..', '..', 'apps', 'ehl-spectral')
REF = os.path.join(HERE, 'ref')
Q = ['c', 'A', 'B', 'E', 'h_min', 'x_h_min', 'h0', 'p_max', 'x_p_max',
     'outlet_offset', 'inlet_width', 'x_rupture', 'cavitated_length',
     'Omega', 'lambda', 'D']


def ref(args):
    p = subprocess.run([REF] + args, capture_output=True, text=True)
    out = {}
    for line in p.stdout.splitlines():
        w = line.split()
        if w[0] == 'status':
            out['_status'] = int(w[1])
            out['_wall'] = float(w[-1])
            out['_x'] = (float(w[9]), float(w[10]))
            continue
        v = float(w[1])
        out[w[0]] = None if math.isnan(v) else v
    if p.returncode not in (0,):
        sys.stderr.write('ref %s: rc %d %s\n' % (' '.join(args), p.returncode, p.stderr.strip()))
    return out


def cli(args):
    p = subprocess.run([CLI, '--format', 'json'] + args, capture_output=True, text=True)
    try:
        j = json.loads(p.stdout)
    except ValueError:
        sys.stderr.write('cli %s: rc %d %s\n' % (' '.join(args), p.returncode, p.stderr))
        return None, p.returncode
    return j, p.returncode


def audit(name, cargs, rargs, ns, dom):
    if cargs[0].startswith('@'):
        # @FILE:K: state K of a --sliding or physical-units JSON; the domain
        # is the graded grid's default at its Lambda
        path, k = cargs[0][1:].rsplit(':', 1)
        top = json.load(open(path))
        j = dict(top['states'][int(k)])
        rc = 0
        j.setdefault('status', top.get('converged'))
        d = ref(rargs + ['mode=solve', 'n=64'])
        j['x_min'], j['x_max'] = d['_x']
    else:
        j, rc = cli(cargs)
    if j is None or j.get('x_min') is None:
        print('== %s: cli rc %d, no solution (%s)' % (name, rc, j.get('message') if j else ''))
        return []
    x0, x1 = j['x_min'], j['x_max']
    big = ['xmin=%r' % (dom * x0), 'xmax=%r' % (dom * x1)]
    lev = [ref(rargs + ['mode=solve', 'n=%d' % n] + big) for n in ns]
    own = [ref(rargs + ['mode=solve', 'n=%d' % n, 'xmin=%r' % x0, 'xmax=%r' % x1])
           for n in ns[-2:]]
    print('== %s: cli rc %d, n %s, [%g, %g], status %s, tol %s; ref walls %s' % (
        name, rc, j['n'], x0, x1, j['status'], 'met' if rc == 0 else '?',
        ' '.join('%.1f' % l.get('_wall', -1) for l in lev)))
    print('%-15s %-22s %-9s %-9s %-7s %-9s %-9s %s' % (
        'quantity', 'value', 'bar', '|v-ref|', 'ratio', 'ref_acc', 'dom_chg', 'conv-ratio'))
    rows = []
    for q in Q:
        v = j.get(q)
        e = j['error_estimate'].get(q)
        if v is not None and e is None:
            print('%-15s %s: no bar reported' % (q, v))
            continue
        f = [l.get(q) for l in lev]
        if v is None or any(x is None for x in f):
            if v is not None or any(x is not None for x in f):
                print('%-15s %s %s  ref %s' % (q, v, e, f))
            continue
        if 'cav=1' in rargs:
            # a free boundary: no extrapolation (doc/model.md sec. 8); the
            # finest raw value, its accuracy its last difference
            R = list(f[1:])
        else:
            R = [f[k] + (f[k] - f[k - 1]) / 3 for k in range(1, len(f))]
        r = R[-1]
        d1 = abs(f[-1] - f[-2]); d0 = abs(f[-2] - f[-3])
        conv = d0 / d1 if d1 > 0 else float('inf')
        rd1 = abs(R[-1] - R[-2]); rd0 = abs(R[-2] - R[-3]) if len(R) > 2 else float('nan')
        rconv = rd0 / rd1 if rd1 > 0 else float('inf')
        g = [l.get(q) for l in own]
        if None in g:
            dchg = float('nan')
        elif 'cav=1' in rargs:
            dchg = abs(r - g[1])
        else:
            dchg = abs(r - (g[1] + (g[1] - g[0]) / 3))
        acc = abs(R[-1] - R[-2]) + dchg / 3
        err = abs(v - r)
        ratio = err / e if e else float('inf')
        flag = ''
        if ratio > 1 and err > acc:
            flag = '  <== UNDER-COVERS'
        elif ratio > 1:
            flag = '  (?: ref not accurate enough)'
        print('%-15s % .15g %-9.2e %-9.2e %-7.3f %-9.2e %-9.2e %.2f %.1f%s' % (
            q, v, e, err, ratio, acc, dchg, conv, rconv, flag))
        rows.append((name, q, v, e, err, ratio, acc))
    sys.stdout.flush()
    return rows


def main():
    a = sys.argv[1:]
    ns = [1024, 2048, 4096, 8192]
    dom = 4.0
    while a and a[0].startswith('--'):
        if a[0] == '--ns':
            ns = [int(x) for x in a[1].split(',')]
        elif a[0] == '--dom':
            dom = float(a[1])
        a = a[2:]
    for c in a:
        name, cargs, rargs = c.split('|')
        audit(name, cargs.split(), rargs.split(), ns, dom)


if __name__ == '__main__':
    main()
