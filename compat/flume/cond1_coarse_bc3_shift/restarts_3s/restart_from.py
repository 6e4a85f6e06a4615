"""Restart copy of a run at one of its frames, every velocity scaled (REPORT.md, "C_d
calibration, the stock SPS run and the momentum-conserving shift").

    python3 restart_from.py SRC DST PART_k VFACTOR

copies SRC's case files to DST, keeps PART_k with every velocity x VFACTOR (1.0 writes the
frame byte for byte), cuts DT after row k, empties FLUME_FORCES and ENERGY to their headers,
writes RESTART for frame k and sets INDAT's restart record (37) to 3. Then edit DST/INDAT
(C_d is record 65 of a rough-flume INDAT, the viscosity code record 4, the mixing variant
record 61; a 23rd block record of 1 selects the pairwise shift correction) and run
`sphysics run DST --tmax T`. The restarts of that section use SRC = the shipped
Flume1_coarse_bc3_shift.txt run from t = 0 with PART frames from 0.5 s, PART_0125 (3.00 s).
"""
import sys, os, shutil, numpy as np
src, dst, frame, vf = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
os.makedirs(dst, exist_ok=True)
for f in os.listdir(src):
    if f.startswith('PART_') or f in ('RESTART',): continue
    shutil.copy(os.path.join(src, f), dst)
k = int(frame.split('_')[1])
for f in ('FLUME_FORCES', 'ENERGY'):
    p = os.path.join(dst, f)
    if os.path.exists(p):
        lines = open(p).readlines(); open(p, 'w').writelines(lines[:1])
dtl = open(os.path.join(src, 'DT')).readlines()
open(os.path.join(dst, 'DT'), 'w').writelines(dtl[:k + 1])
lines = open(os.path.join(src, 'INDAT')).read().split('\n')
lines[36] = '           3'
open(os.path.join(dst, 'INDAT'), 'w').write('\n'.join(lines))
def fmt(x):
    if x == 0: return '  0.00000000E+00'
    e = int(np.floor(np.log10(abs(x)))) + 1; m = x / 10.0**e
    if abs(m) >= 0.999999995: m /= 10; e += 1
    s = '%.8f' % abs(m); s = s[1:] if s.startswith('0') else s
    return ('%16s' % (('-' if x < 0 else '') + '0' + s + 'E%+03d' % e))
raw = open(os.path.join(src, frame)).read().split('\n')
with open(os.path.join(dst, frame), 'w') as f:
    for l in raw:
        if not l.strip(): continue
        cols = [l[i:i + 16] for i in range(0, len(l), 16)]
        for c in (3, 4, 5):
            cols[c] = fmt(float(cols[c]) * vf)
        f.write(''.join(cols) + '\n')
rows = [l.split() for l in dtl[1:] if l.strip()]
t, dt = float(rows[k - 1][0]), float(rows[k - 1][3])
itime = int(open(os.path.join(src, 'RESTART')).read().split()[0])
open(os.path.join(dst, 'RESTART'), 'w').write('%8d%s%8d%s\n' % (itime, fmt(t), k, fmt(dt)))
print('frame time', t, 'dt', dt, 'v x', vf)
