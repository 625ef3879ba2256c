#!/usr/bin/env python3
"""Writes configs/robots/anymal_c.urdf from docs/previous_work.md, section 6 (no dependencies).

Legs follow the raw URDF chain (6.2) with the raw link inertials (6.3) and the collision shapes
(6.5). The base's 41 fixed links are not listed individually in docs/previous_work.md, so the base
link here carries the merged base of 6.4 minus the four HAA drives, which stay separate fixed
links: merging them back (as the loader does) reproduces 6.4's base mass, COM and inertia.
Usage: python3 configs/robots/make_anymal_c_urdf.py > configs/robots/anymal_c.urdf
"""
import math

PI = math.pi
R150 = 2.61799


def rot_rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def mm(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def tr(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def compose(X1, X2):  # X = (R, p)
    return (mm(X1[0], X2[0]), add(X1[1], mv(X1[0], X2[1])))


def pose(xyz, rpy):
    return (rot_rpy(*rpy), list(xyz))


DRIVE = dict(m=2.04, com=(-0.063, 7e-5, 0.00046), I=(0.001053013, 0.001805509, 0.001765827, 4.527e-5, 8.855e-5, 9.909e-5))
TINY = dict(m=0.001, com=(0, 0, 0), I=(1e-6, 1e-6, 1e-6, 0, 0, 0))
HIPF = dict(m=0.74, com=(0.048, 0.008, -0.003), I=(0.001393106, 0.003798579, 0.003897509, 8.4012e-5, 2.3378e-5, 7.1319e-5))
THIF = dict(m=1.03, com=(0, 0.018, -0.169), I=(0.018644469, 0.019312599, 0.002838361, 5.2e-8, 1.0157e-5, 0.002520077))
SHAF = dict(m=0.33742, com=(0.03463, 0.00688, 0.00098), I=(0.00032748005, 0.00110974122, 0.00089388521, 2.142561e-5, 1.33942e-5, 7.601e-8))
FOOT = dict(m=0.25, com=(0.00948, -0.00948, 0.1468), I=(0.00317174097, 0.00317174092, 8.319196e-5, 2.63048e-6, 6.815581e-5, 6.815583e-5))


def mirror(d, leg, foot=False):
    sx = -1 if leg[1] == 'H' else 1
    sy = -1 if leg[0] == 'R' else 1
    c = d['com']
    Ixx, Iyy, Izz, Ixy, Ixz, Iyz = d['I']
    if foot:  # foot COM y is -0.00948 on LF; RF +, LH (-,-), RH (-,+)
        com = (c[0] * sx, c[1] * sy, c[2])
    else:
        com = (c[0] * sx, c[1] * sy, c[2])
    return dict(m=d['m'], com=com, I=(Ixx, Iyy, Izz, Ixy * sx * sy, Ixz * sx, Iyz * sy))


LEGS = ['LF', 'LH', 'RF', 'RH']
SIGN = {  # per leg: values from the table of docs/previous_work.md, section 6.2
    'LF': dict(haa_xyz=(0.2999, 0.104, 0), haa_rpy=(R150, 0, 0), hip_rpy=(-R150, 0, 0), hfe_xyz=(0.0599, 0.08381, 0), z=PI / 2, ax=(1, 1, 1), foot=(0.08795, 0.01305)),
    'RF': dict(haa_xyz=(0.2999, -0.104, 0), haa_rpy=(-R150, 0, 0), hip_rpy=(R150, 0, 0), hfe_xyz=(0.0599, -0.08381, 0), z=-PI / 2, ax=(1, -1, -1), foot=(0.08795, -0.01305)),
    'LH': dict(haa_xyz=(-0.2999, 0.104, 0), haa_rpy=(-R150, 0, -PI), hip_rpy=(-R150, 0, -PI), hfe_xyz=(-0.0599, 0.08381, 0), z=PI / 2, ax=(-1, 1, 1), foot=(-0.08795, 0.01305)),
    'RH': dict(haa_xyz=(-0.2999, -0.104, 0), haa_rpy=(R150, 0, -PI), hip_rpy=(R150, 0, -PI), hfe_xyz=(-0.0599, -0.08381, 0), z=-PI / 2, ax=(-1, -1, -1), foot=(-0.08795, -0.01305)),
}

out = []
fmt = lambda v: ' '.join('%.9g' % x for x in v)


def link(name, d=None, collisions=()):
    out.append('  <link name="%s">' % name)
    if d:
        I = d['I']
        out.append('    <inertial>\n      <origin xyz="%s" rpy="0 0 0"/>\n      <mass value="%.9g"/>' % (fmt(d['com']), d['m']))
        out.append('      <inertia ixx="%.9g" iyy="%.9g" izz="%.9g" ixy="%.9g" ixz="%.9g" iyz="%.9g"/>\n    </inertial>' % I)
    for xyz, rpy, geom in collisions:
        out.append('    <collision>\n      <origin xyz="%s" rpy="%s"/>\n      <geometry>%s</geometry>\n    </collision>' % (fmt(xyz), fmt(rpy), geom))
    out.append('  </link>')


def joint(name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None):
    out.append('  <joint name="%s" type="%s">\n    <parent link="%s"/>\n    <child link="%s"/>' % (name, kind, parent, child))
    out.append('    <origin xyz="%s" rpy="%s"/>' % (fmt(xyz), fmt(rpy)))
    if axis:
        out.append('    <axis xyz="%s"/>\n    <limit effort="80" velocity="20"/>\n    <dynamics damping="0" friction="0"/>' % fmt(axis))
    out.append('  </joint>')


# Base remainder: merged base (6.4) minus the four HAA drives placed by their fixed joints.
M_BASE, C_BASE = 26.37317, (-0.01779, -0.00018, 0.00850)
I_BASE = (0.216712, 1.785162, 1.833699, 0.009224, 0.058933, -0.000164)


def inertia_matrix(I):
    Ixx, Iyy, Izz, Ixy, Ixz, Iyz = I
    return [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]


def shift(Ic, m, d):  # inertia about a point displaced by -d from the COM (parallel axis)
    dd = sum(x * x for x in d)
    return [[Ic[i][j] + m * ((dd if i == j else 0) - d[i] * d[j]) for j in range(3)] for i in range(3)]


I_total_O = shift(inertia_matrix(I_BASE), M_BASE, C_BASE)  # about base origin
m_rest, mc_rest = M_BASE, [M_BASE * c for c in C_BASE]
I_rest_O = [row[:] for row in I_total_O]
for leg in LEGS:
    s = SIGN[leg]
    X = pose(s['haa_xyz'], s['haa_rpy'])
    com = add(X[1], mv(X[0], DRIVE['com']))
    Ic = mm(mm(X[0], inertia_matrix(DRIVE['I'])), tr(X[0]))
    Io = shift(Ic, DRIVE['m'], com)
    m_rest -= DRIVE['m']
    mc_rest = [mc_rest[i] - DRIVE['m'] * com[i] for i in range(3)]
    I_rest_O = [[I_rest_O[i][j] - Io[i][j] for j in range(3)] for i in range(3)]
c_rest = [x / m_rest for x in mc_rest]
I_rest_c = shift(I_rest_O, -m_rest, c_rest)  # back to the remainder's own COM
BASE = dict(m=m_rest, com=tuple(c_rest), I=(I_rest_c[0][0], I_rest_c[1][1], I_rest_c[2][2], I_rest_c[0][1], I_rest_c[0][2], I_rest_c[1][2]))

out.append('<?xml version="1.0"?>')
out.append('<!-- ANYmal C for mtac, written by configs/robots/make_anymal_c_urdf.py from')
out.append('     previous_work_facts.md section 6 (legged_gym anymal_c URDF). Meshes omitted. -->')
out.append('<robot name="anymal_c">')
link('base', BASE, [((0, 0, 0), (0, PI / 2, 0), '<cylinder radius="0.1" length="0.75"/>')])
for leg in LEGS:
    s = SIGN[leg]
    ax = s['ax']
    shank_y = -0.1 if leg in ('LF', 'RH') else 0.1
    joint('base_to_%s_HAA_drive' % leg, 'fixed', 'base', '%s_HAA_drive' % leg, s['haa_xyz'], s['haa_rpy'])
    link('%s_HAA_drive' % leg, DRIVE)
    joint('%s_HAA' % leg, 'revolute', '%s_HAA_drive' % leg, '%s_HIP' % leg, axis=(ax[0], 0, 0))
    link('%s_HIP' % leg, TINY)
    joint('%s_HIP_to_hip_fixed' % leg, 'fixed', '%s_HIP' % leg, '%s_hip_fixed' % leg, rpy=s['hip_rpy'])
    link('%s_hip_fixed' % leg, mirror(HIPF, leg))
    joint('%s_hip_fixed_to_HFE_drive' % leg, 'fixed', '%s_hip_fixed' % leg, '%s_HFE_drive' % leg, s['hfe_xyz'], (0, 0, s['z']))
    link('%s_HFE_drive' % leg, DRIVE)
    joint('%s_HFE' % leg, 'revolute', '%s_HFE_drive' % leg, '%s_THIGH' % leg, axis=(ax[1], 0, 0))
    link('%s_THIGH' % leg, TINY)
    joint('%s_THIGH_to_thigh_fixed' % leg, 'fixed', '%s_THIGH' % leg, '%s_thigh_fixed' % leg, rpy=(0, 0, -s['z']))
    link('%s_thigh_fixed' % leg, mirror(THIF, leg))
    ky = 0.1003 if leg[0] == 'L' else -0.1003
    joint('%s_thigh_fixed_to_KFE_drive' % leg, 'fixed', '%s_thigh_fixed' % leg, '%s_KFE_drive' % leg, (0, ky, -0.285), (0, 0, s['z']))
    link('%s_KFE_drive' % leg, DRIVE, [((-0.07, 0, 0), (0, PI / 2, 0), '<cylinder radius="0.06" length="0.08"/>')])
    joint('%s_KFE' % leg, 'revolute', '%s_KFE_drive' % leg, '%s_SHANK' % leg, axis=(ax[2], 0, 0))
    link('%s_SHANK' % leg, TINY, [((0.01, shank_y, -0.2), (0, 0, 0), '<cylinder radius="0.0175" length="0.2"/>')])
    joint('%s_SHANK_to_shank_fixed' % leg, 'fixed', '%s_SHANK' % leg, '%s_shank_fixed' % leg, rpy=(0, 0, -s['z']))
    link('%s_shank_fixed' % leg, mirror(SHAF, leg))
    joint('%s_shank_fixed_to_FOOT' % leg, 'fixed', '%s_shank_fixed' % leg, '%s_FOOT' % leg, (s['foot'][0], s['foot'][1], -0.33797))
    link('%s_FOOT' % leg, mirror(FOOT, leg, foot=True), [((0, 0, 0.0225), (0, 0, 0), '<sphere radius="0.03"/>')])
out.append('</robot>')
print('\n'.join(out))
