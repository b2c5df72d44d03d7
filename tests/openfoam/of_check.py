#!/usr/bin/env python3
"""Integration checks of pcddFoam (issue 4), one check per ctest test.

usage: of_check.py --solver BIN --cases DIR --work DIR CHECK

Each check copies a case from tests/openfoam/cases into its own work folder, writes the
particles it needs (seeded, so every run is the same), runs the stock OpenFOAM tools and
pcddFoam, and compares with an independent reference: stock pimpleFoam, the analytic plane
Poiseuille profile, Ergun's and Wen & Yu's published correlations, conservation laws, a
serial run. Plain Python 3 (no numpy) so that it runs wherever OpenFOAM runs.
Exit 0 = pass; anything else = fail, with the numbers printed.
"""
import argparse
import math
import os
import random
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd import ReadError  # noqa: E402
from pcdd.checks import fail  # noqa: E402
from pcdd.foam import internal_field, time_dirs  # noqa: E402

ARGS = None


def run(cmd, cwd, log, expect_ok=True):
    """Runs cmd (list) in cwd, output to cwd/log; returns (returncode, output)."""
    with open(os.path.join(cwd, log), "w") as out:
        proc = subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
    text = open(os.path.join(cwd, log)).read()
    if expect_ok and proc.returncode != 0:
        print(text[-3000:])
        fail("%s exited with %d (log %s/%s)" % (" ".join(cmd), proc.returncode, cwd, log))
    return proc.returncode, text


def case(name, copy_as=None):
    dst = os.path.join(ARGS.work, copy_as or name)
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(os.path.join(ARGS.cases, name), dst)
    return dst


def block_mesh(d):
    run(["blockMesh"], d, "log.blockMesh")


def solver(d, log="log.pcddFoam", extra=(), expect_ok=True):
    return run([ARGS.solver] + list(extra), d, log, expect_ok)


def latest_time(d):
    times = time_dirs(d)
    if not times:
        fail("no time folder written in " + d)
    return times[-1]


def _parse_list(kind, n, body):
    if kind == "scalar":
        # short lists are written on one line: "4(a b c d);"
        return [float(v) for v in body.split(")")[0].split()[:n]]
    vals = re.findall(r"\(([^()]*)\)", body)[:n]
    return [tuple(float(x) for x in v.split()) for v in vals]


def read_internal(path):
    """internalField of an ASCII OpenFOAM field, one value per cell (a uniform field fails)."""
    try:
        return internal_field(path)
    except ReadError as e:
        fail(str(e))


def read_patch(path, patch):
    """The 'value' list of one patch of an ASCII field."""
    s = open(path).read()
    b = s.index("boundaryField")
    m = re.search(r"\b%s\s*\{[^}]*?value\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(" % patch,
                  s[b:], re.S)
    if not m:
        u = re.search(r"\b%s\s*\{[^}]*?value\s+uniform\s+([^;]+);" % patch, s[b:], re.S)
        if not u:
            fail("no value for patch %s in %s" % (patch, path))
        # uniform: one value per face of the patch (face count from polyMesh/boundary)
        case_dir = os.path.dirname(os.path.dirname(path))
        bnd = open(os.path.join(case_dir, "constant", "polyMesh", "boundary")).read()
        nf = re.search(r"\b%s\s*\{[^}]*?nFaces\s+(\d+);" % patch, bnd, re.S)
        if not nf:
            fail("patch %s not in %s/constant/polyMesh/boundary" % (patch, case_dir))
        return [float(u.group(1))] * int(nf.group(1))
    return _parse_list(m.group(1), int(m.group(2)), s[b + m.end():])


def write_particles(path, particles):
    with open(path, "w") as f:
        f.write("# x y z vx vy vz d   (written by tests/openfoam/of_check.py)\n")
        for (x, y, z, d) in particles:
            f.write("%.17g %.17g %.17g 0 0 0 %.17g\n" % (x, y, z, d))


# ----------------------------------------------------------------------------- references
MU, RHO = 1.7e-5, 1.28


def ergun_dpdl(eps, us, d, mu=MU, rho=RHO):
    """Ergun (1952): -dp/dx = 150 (1-e)^2 mu U/(e^3 d^2) + 1.75 (1-e) rho U^2/(e^3 d)."""
    return (150.0 * (1 - eps) ** 2 * mu * us / (eps ** 3 * d ** 2)
            + 1.75 * (1 - eps) * rho * us ** 2 / (eps ** 3 * d))


def wen_yu_dpdl(eps, us, d, mu=MU, rho=RHO):
    """Wen & Yu (1966) in Gidaspow's exchange-coefficient form, model A steady bed:
    K = 3/4 Cd e (1-e) rho |w| e^-2.65 / d, |w| = U/e, Re_s = e rho |w| d / mu = rho U d / mu,
    Cd = 24/Re_s (1 + 0.15 Re_s^0.687) (Re_s < 1000); -e dp/dx = K |w|."""
    w = us / eps
    re_s = rho * us * d / mu
    cd = 24.0 / re_s * (1 + 0.15 * re_s ** 0.687) if re_s < 1000 else 0.44
    k = 0.75 * cd * eps * (1 - eps) * rho * w * eps ** -2.65 / d
    return k * w / eps


# ----------------------------------------------------------------------------- beds
def stratified_bed(nx, ny, nz, dx, dy, dz, y0, rows, per_cell, d, seed, quasi2d):
    """per_cell particles at random inside each bed cell, each wholly inside its cell, so
    that every bed cell has exactly the same porosity (random positions, no cell-to-cell
    scatter). quasi2d: z is the slab mid-plane."""
    rnd = random.Random(seed)
    r = 0.5 * d
    out = []
    for j in range(rows):
        for k in range(nz):
            for i in range(nx):
                for _ in range(per_cell):
                    x = i * dx + r + rnd.random() * (dx - 2 * r)
                    y = y0 + j * dy + r + rnd.random() * (dy - 2 * r)
                    z = 0.5 * dz if quasi2d else k * dz + r + rnd.random() * (dz - 2 * r)
                    out.append((x, y, z, d))
    return out


def random_bed_2d(width, y0, y1, n, d, t, seed):
    """n particles uniformly at random in the slab region, overlapping cell faces."""
    rnd = random.Random(seed)
    r = 0.5 * d
    return [(r + rnd.random() * (width - 2 * r), y0 + rnd.random() * (y1 - y0), 0.5 * t, d)
            for _ in range(n)]


def porosity_2d_to_3d(e2):
    return 1 - 2 / math.sqrt(math.pi * math.sqrt(3)) * (1 - e2) ** 1.5


def cells_in_rows(nx, ny, nz, rows):
    """blockMesh cell numbers (x fastest, then y, then z) of the cells in the y-rows."""
    return [i + nx * (j + ny * k) for k in range(nz) for j in rows for i in range(nx)]


def mean_inlet_pressure(d, t, nx, ny, nz, rho=RHO):
    """Inlet pressure [Pa] = mean over the first cell row (p zeroGradient at the inlet, no
    loss upstream of the bed); the outlet is p = 0."""
    p = read_internal(os.path.join(d, t, "p"))
    cells = cells_in_rows(nx, ny, nz, [0])
    return rho * sum(p[c] for c in cells) / len(cells)


# ----------------------------------------------------------------------------- checks
def check_channel_vs_pimpleFoam():
    """Porosity 1, no particles: pcddFoam must reproduce stock pimpleFoam."""
    a = case("channel", "channel_pimpleFoam")
    b = case("channel", "channel_pcddFoam")
    # pimpleFoam's own face interpolation (the default seriesResistance differs from it
    # at discretisation level where rAU varies, e.g. near walls).
    with open(os.path.join(b, "constant", "pcddProperties"), "a") as f:
        f.write("momentumInterpolation linear;\n")
    block_mesh(a)
    block_mesh(b)
    run(["pimpleFoam"], a, "log.pimpleFoam")
    solver(b)
    t = latest_time(a)
    if latest_time(b) != t:
        fail("different end times %s %s" % (t, latest_time(b)))
    ua, ub = read_internal(os.path.join(a, t, "U")), read_internal(os.path.join(b, t, "U"))
    pa, pb = read_internal(os.path.join(a, t, "p")), read_internal(os.path.join(b, t, "p"))
    umax = max(abs(c) for u in ua for c in u)
    pmax = max(abs(x) for x in pa)
    du = max(abs(x - y) for u, v in zip(ua, ub) for x, y in zip(u, v)) / umax
    dp = max(abs(x - y) for x, y in zip(pa, pb)) / pmax
    print("max |U_pcdd - U_pimple| / max|U| = %.3e, max |p diff| / max|p| = %.3e" % (du, dp))
    # Both solve to 1e-12 absolute; pcddFoam's extra continuity-weighted term is of the
    # size of the continuity error. 1e-8 is the solver-tolerance level after 200 steps.
    if du > 1e-8 or dp > 1e-8:
        fail("pcddFoam differs from pimpleFoam beyond solver tolerance")
    print("PASS")


def check_channel_poiseuille():
    """Developed laminar flow between plates: u(y) = 6 U y (H - y) / H^2 within 1 %."""
    b = case("channel", "channel_poiseuille")
    block_mesh(b)
    solver(b)
    t = latest_time(b)
    u = read_internal(os.path.join(b, t, "U"))
    nx, ny, h, um = 25, 20, 0.01, 0.1
    worst = 0.0
    for i in (nx - 6, nx - 1):  # two columns past the entrance length (~1.2 H)
        for j in range(ny):
            y = (j + 0.5) * h / ny
            ua = 6 * um * y * (h - y) / h ** 2
            worst = max(worst, abs(u[j * nx + i][0] - ua) / (1.5 * um))
    print("max |u - u_Poiseuille| / u_max = %.4f" % worst)
    if worst > 0.01:
        fail("Poiseuille profile off by more than 1 %")
    print("PASS")


def _bed3d(law, coeffs=None):
    """coeffs: the text of the law's <law>Coeffs (default: none, cell porosity)."""
    d_p, per_cell = 200e-6, 131
    c = case("bed3D", "bed3D_" + law + ("_coeffs" if coeffs else ""))
    parts = stratified_bed(2, 6, 2, 1e-3, 1e-3, 1e-3, 3e-3, 6, per_cell, d_p, 3, False)
    write_particles(os.path.join(c, "constant", "particles.dat"), parts)
    props = os.path.join(c, "constant", "pcddProperties")
    s = open(props).read().replace("dragModel       Ergun;", "dragModel       %s;" % law)
    if coeffs:
        s += "%sCoeffs { %s }\n" % (law, coeffs)
    open(props, "w").write(s)
    block_mesh(c)
    _, out = solver(c)
    print("\n".join(l for l in out.splitlines() if l.startswith("pcddFoam: drag law")))
    t = latest_time(c)
    alpha = read_internal(os.path.join(c, t, "alpha"))
    bed = [alpha[k] for k in cells_in_rows(2, 12, 2, range(3, 9))]
    eps = sum(bed) / len(bed)
    eps_exact = 1 - per_cell * math.pi * d_p ** 3 / 6 / 1e-9
    print("bed porosity measured %.6f (particle volumes: %.6f), spread %.2e"
          % (eps, eps_exact, max(bed) - min(bed)))
    if abs(eps - eps_exact) > 1e-9:
        fail("porosity of the bed cells is not the particles' volume fraction")
    dp = mean_inlet_pressure(c, t, 2, 12, 2)
    return dp, eps, d_p


def check_bed3d(law, ref):
    dp, eps, d_p = _bed3d(law)
    expect = ref(eps, 0.5, d_p) * 6e-3
    err = (dp - expect) / expect
    print("%s: pressure drop %.3f Pa, correlation %.3f Pa, error %+.3f %%" % (law, dp, expect,
                                                                            100 * err))
    if abs(err) > 0.02:
        fail("pressure drop differs from the correlation by more than 2 %")
    print("PASS")


def check_bed3d_gidaspow_switch():
    """Gidaspow with its switch porosity moved from 0.8 to 0.4 (GidaspowCoeffs): the bed at
    eps 0.45, Ergun's by default, gets Wen-Yu's drag, so the pressure drop is Wen-Yu's closed
    form (within 2 %, as bed3D_WenYu) and not Ergun's."""
    dp, eps, d_p = _bed3d("Gidaspow", "porosity cell; switchPorosity 0.4;")
    wen_yu, ergun = wen_yu_dpdl(eps, 0.5, d_p) * 6e-3, ergun_dpdl(eps, 0.5, d_p) * 6e-3
    err, off = (dp - wen_yu) / wen_yu, (dp - ergun) / ergun
    print("Gidaspow, switchPorosity 0.4, eps %.4f: pressure drop %.3f Pa, Wen-Yu %.3f Pa (%+.3f %%), "
          "Ergun %.3f Pa (%+.3f %%)" % (eps, dp, wen_yu, 100 * err, ergun, 100 * off))
    if abs(err) > 0.02:
        fail("pressure drop differs from Wen-Yu's by more than 2 %")
    if abs(off) < 0.05:
        fail("pressure drop within 5 % of Ergun's: the switch did not move")
    print("PASS")


def check_bed2d_ergun():
    """Quasi-2D bed (convention doc/design.md §1.4): drag law fed ε_3D = f(ε_2D). The expected
    pressure drop is worked out here from the particle count and a force balance, not from
    the solver's conversion factors:
      1. N = 4 cells × 24 rows × 20 = 1920 spheres of d = 54 µm, each wholly inside its cell
         (stratified_bed), in a slab of width W = 1 mm and thickness t = 54 µm (blockMeshDict);
      2. continuity: the interstitial gas velocity in the bed is u = U/ε_3D, U = 0.5 m/s;
      3. each sphere's drag is Ergun's exchange coefficient in Gidaspow's form (D. Gidaspow,
         Multiphase Flow and Fluidization, 1994, the ε < 0.8 branch of his model:
         β = 150 (1-ε)² μ/(ε d²) + 1.75 (1-ε) ρ |u|/d per unit volume, per particle
         V_p/(1-ε) of it): F = V_p [150 (1-ε) μ/(ε d²) + 1.75 ρ u/d] u at ε = ε_3D;
      4. steady 1D momentum balance of the gas in model A (doc/design.md §1.5: −ε ∇p − S_p/ρ_g,
         slip side walls carry no shear in this plug flow): ε_3D ΔP W t = N F, so
         ΔP = N F/(ε_3D W t).
    Ergun's own packed-bed ΔP at ε_3D is printed beside it: the two differ by the slab's
    sphere fraction (2/3)(1 − ε_2D) against 1 − ε_3D (doc/design.md §1.5, open question 2D)."""
    d_p, per_cell, dx = 54e-6, 20, 0.25e-3
    nx, rows, width, t_slab, u_in, bed_len = 4, 24, 1e-3, 54e-6, 0.5, 24 * 0.25e-3
    c = case("bed2D", "bed2D_Ergun")
    parts = stratified_bed(nx, 48, 1, dx, dx, d_p, 3e-3, rows, per_cell, d_p, 5, True)
    write_particles(os.path.join(c, "constant", "particles.dat"), parts)
    block_mesh(c)
    solver(c)
    t = latest_time(c)
    e2 = read_internal(os.path.join(c, t, "alpha2D"))
    e3 = read_internal(os.path.join(c, t, "alpha"))
    bed_rows = cells_in_rows(nx, 48, 1, range(12, 36))
    bed2, bed3 = [e2[k] for k in bed_rows], [e3[k] for k in bed_rows]
    eps2 = sum(bed2) / len(bed2)
    eps3 = sum(bed3) / len(bed3)
    eps2_exact = 1 - per_cell * math.pi * d_p ** 2 / 4 / dx ** 2
    print("area porosity %.6f (exact %.6f), 3D-equivalent %.6f (formula %.6f)"
          % (eps2, eps2_exact, eps3, porosity_2d_to_3d(eps2_exact)))
    if abs(eps2 - eps2_exact) > 1e-9 or abs(eps3 - porosity_2d_to_3d(eps2_exact)) > 1e-9:
        fail("cell porosity is not the exact disc area fraction / its 3D conversion")
    dp = mean_inlet_pressure(c, t, nx, 48, 1)
    n_part = len(parts)
    if n_part != nx * rows * per_cell:
        fail("the bed holds %d particles, not %d" % (n_part, nx * rows * per_cell))
    u = u_in / eps3                                            # step 2
    vp = math.pi * d_p ** 3 / 6
    f_one = vp * (150 * (1 - eps3) * MU / (eps3 * d_p ** 2) + 1.75 * RHO * u / d_p) * u  # 3
    expect = n_part * f_one / (eps3 * width * t_slab)          # step 4
    err = (dp - expect) / expect
    packed = ergun_dpdl(eps3, u_in, d_p) * bed_len
    print("pressure drop %.3f Pa; force balance N F/(eps W t) = %d x %.4e N / (%.5f x %g x %g m^2)"
          " = %.3f Pa, error %+.3f %%; a packed bed at eps_3D (Ergun 1952): %.3f Pa (x %.4f)"
          % (dp, n_part, f_one, eps3, width, t_slab, expect, 100 * err, packed, expect / packed))
    if abs(err) > 0.02:
        fail("quasi-2D pressure drop differs from the force balance on the spheres by more than 2 %")
    print("PASS")


def kernel_porosity_2d(parts, h, t, width, filling_ratio, floor=0.36):
    """doc/design.md §1.1 by hand: ε_i = 1 − λ Σ_j W2D(r_ij, h) π d_j³/6 / t, self included, mirror
    images across the walls x = 0 and x = width, λ = ε_ts N / Σ_i S_i; quintic spline."""
    sigma = 7.0 / (478.0 * math.pi * h * h)
    reach = 3 * h

    def w(q):
        if q >= 3:
            return 0.0
        v = (3 - q) ** 5
        if q < 2:
            v -= 6 * (2 - q) ** 5
        if q < 1:
            v += 15 * (1 - q) ** 5
        return sigma * v

    pts = [(x, y, math.pi * d ** 3 / 6 / t) for (x, y, z, d) in parts]
    src = list(pts)
    src += [(-x, y, v) for (x, y, v) in pts if x < reach]
    src += [(2 * width - x, y, v) for (x, y, v) in pts if width - x < reach]
    grid = {}
    for k, (x, y, v) in enumerate(src):
        grid.setdefault((int(math.floor(x / reach)), int(math.floor(y / reach))), []).append(k)
    sums = []
    for (x, y, v) in pts:
        cx, cy = int(math.floor(x / reach)), int(math.floor(y / reach))
        s = 0.0
        for gx in (cx - 1, cx, cx + 1):
            for gy in (cy - 1, cy, cy + 1):
                for k in grid.get((gx, gy), ()):
                    xs, ys, vs = src[k]
                    s += w(math.hypot(x - xs, y - ys) / h) * vs
        sums.append(s)
    lam = filling_ratio * len(pts) / sum(sums)
    return lam, [max(1 - lam * s, floor) for s in sums]


def check_bed2d_kernel():
    """Drag fed the kernel porosity (computed on the gas side for a file source): the total
    drag on the particles equals Σ_i β_Ergun(ε_i, w) w worked by hand from the published
    Ergun coefficient, with ε_i from the quintic kernel with wall mirrors and λ calibrated to
    the filling ratio, and w the gas velocity of the particle's cell (each particle lies wholly
    in one cell; the drag varies between cells, so the flow is not exactly 1D)."""
    d_p, per_cell, dx, width, h = 54e-6, 20, 0.25e-3, 1e-3, 2.5 * 54e-6
    c = case("bed2D", "bed2D_kernel")
    parts = stratified_bed(4, 48, 1, dx, dx, d_p, 3e-3, 24, per_cell, d_p, 5, True)
    write_particles(os.path.join(c, "constant", "particles.dat"), parts)
    fill = len(parts) * math.pi * d_p ** 3 / 6 / (width * 6e-3 * d_p)
    with open(os.path.join(c, "constant", "pcddProperties"), "a") as f:
        f.write("ErgunCoeffs { porosity kernel; h %.17g; fillingRatio %.17g; }\n" % (h, fill))
    block_mesh(c)
    solver(c)
    lam, eps = kernel_porosity_2d(parts, h, d_p, width, fill)
    e2 = 1 - per_cell * math.pi * d_p ** 2 / 4 / dx ** 2
    t = latest_time(c)
    u = read_internal(os.path.join(c, t, "U"))
    vp = math.pi * d_p ** 3 / 6
    f_hand = 0.0
    for (x, y, z, d), e in zip(parts, eps):
        uc = u[int(x / dx) + 4 * int(y / dx)]
        w = math.sqrt(sum(c * c for c in uc))
        f_hand += vp * (150 * (1 - e) * MU / (e * d_p ** 2) + 1.75 * RHO * w / d_p) * uc[1]
    f_solver = _conservation_rows(c)[-1][2]
    log = open(os.path.join(c, "log.pcddFoam")).read()
    m = re.findall(r"kernel porosity lambda = ([0-9.eE+-]+)", log)
    lam_solver = float(m[-1]) if m else float("nan")
    rel = abs(f_solver - f_hand) / f_hand
    print("lambda solver %.12f, by hand %.12f; mean kernel porosity %.5f (cell %.5f)"
          % (lam_solver, lam, sum(eps) / len(eps), porosity_2d_to_3d(e2)))
    print("drag on the bed: solver %.10e N, by hand %.10e N, rel %.2e" % (f_solver, f_hand, rel))
    if abs(lam_solver - lam) > 1e-9 * lam or rel > 1e-5:
        fail("kernel-porosity drag differs from the hand computation")
    print("PASS")


RANDOM_BED = dict(width=1e-3, y0=3e-3, y1=9e-3, n=1300, d=54e-6, t=54e-6, seed=11)


def _random_bed_case(name):
    c = case("bed2D", name)
    rb = RANDOM_BED
    parts = random_bed_2d(rb["width"], rb["y0"], rb["y1"], rb["n"], rb["d"], rb["t"], rb["seed"])
    write_particles(os.path.join(c, "constant", "particles.dat"), parts)
    block_mesh(c)
    return c, parts


def _conservation_rows(c):
    rows = [l.split() for l in open(os.path.join(c, "postProcessing", "pcddFoam",
                                                  "conservation.dat")) if not l.startswith("#")]
    return [[float(x) for x in r] for r in rows]


def check_random_bed_conservation():
    c, parts = _random_bed_case("bed2D_conservation")
    solver(c)
    t = latest_time(c)
    # 1. drag: Σ particles = what the momentum equation removes = Σ deposited, every step.
    worst = 0.0
    for r in _conservation_rows(c):
        fp, fm, fd = r[1:4], r[4:7], r[7:10]
        scale = max(abs(x) for x in fp)
        worst = max(worst, max(abs(a - b) for a, b in zip(fp, fm)) / scale,
                    max(abs(a - b) for a, b in zip(fp, fd)) / scale)
    print("drag: max relative |sum_particles - sum_cells| over all steps = %.2e" % worst)
    if worst > 1e-12:
        fail("deposited drag differs from the particles' drag beyond round-off")
    # 2. solid volume from the written area-porosity field (2D convention: a particle's
    #    solid is its disc area times the slab thickness t, cell volume A_c t).
    e2 = read_internal(os.path.join(c, t, "alpha2D"))
    cell_area = 0.25e-3 * 0.25e-3
    solid_cells = sum((1 - e) * cell_area * RANDOM_BED["t"] for e in e2)
    solid_parts = sum(math.pi * p[3] ** 2 / 4 * RANDOM_BED["t"] for p in parts)
    rel = abs(solid_cells - solid_parts) / solid_parts
    print("solid volume: from porosity field %.12e m^3, particles %.12e m^3, rel %.2e"
          % (solid_cells, solid_parts, rel))
    if rel > 1e-11:
        fail("solid volume from the porosity field differs from the particles'")
    # 3. steady gas volume flux in = out through a porosity gradient.
    phi_in = sum(read_patch(os.path.join(c, t, "alphaPhi"), "inlet"))
    phi_out = sum(read_patch(os.path.join(c, t, "alphaPhi"), "outlet"))
    rel = abs(phi_in + phi_out) / abs(phi_in)
    e3 = read_internal(os.path.join(c, t, "alpha"))
    print("gas flux in %.12e, out %.12e m^3/s, rel imbalance %.2e; porosity %.3f .. %.3f"
          % (phi_in, phi_out, rel, min(e3), max(e3)))
    if rel > 1e-9:
        fail("gas volume flux in != out")
    if max(e3) - min(e3) < 0.3:
        fail("the case has no real porosity gradient")
    print("PASS")


def _log_blocks(text):
    """{time name: that step's log block} of a pcddFoam log ("Time = " to the next one)."""
    parts = re.split(r"(?m)^Time = (\S+)$", text)
    return {parts[i]: parts[i + 1].split("ExecutionTime")[0] for i in range(1, len(parts) - 1, 2)}


def check_log_interval():
    """pcddProperties logInterval 3 against logInterval 1 (OpenFOAM's usual every-step log) on
    the random bed: the same fields bit for bit, and log blocks exactly for the first step,
    every third one after it and the last, each one the every-step log's block of that step."""
    runs = {}
    for every in (1, 3):
        c, _ = _random_bed_case("bed2D_log%d" % every)
        with open(os.path.join(c, "constant", "pcddProperties"), "a") as f:
            f.write("\nlogInterval %d;\n" % every)
        _, out = solver(c)
        runs[every] = (c, out)
    (c1, out1), (c3, out3) = runs[1], runs[3]
    t = latest_time(c1)
    for field in ("U", "p", "alpha"):
        a = open(os.path.join(c1, t, field)).read()
        b = open(os.path.join(c3, t, field)).read()
        if a != b:
            fail("field %s at %s differs between logInterval 1 and 3" % (field, t))
    every_step, logged = _log_blocks(out1), _log_blocks(out3)
    steps = list(every_step)
    expected = [steps[k] for k in range(len(steps)) if k % 3 == 0 or k == len(steps) - 1]
    print("steps %d, logged with logInterval 3: %s" % (len(steps), " ".join(logged)))
    if len(steps) < 7:
        fail("the case runs only %d gas steps: too few to tell an interval" % len(steps))
    if list(logged) != expected:
        fail("logInterval 3 logged steps %s, expected %s" % (list(logged), expected))
    for name in expected:
        if logged[name] != every_step[name]:
            fail("the log block of step %s differs from the every-step log's" % name)
    if "Solving for p" not in logged[expected[-1]]:
        fail("the last step's block has no solver lines")
    print("log sizes: every step %d bytes, every third %d bytes" % (len(out1), len(out3)))
    print("PASS")


def check_random_bed_parallel():
    s, _ = _random_bed_case("bed2D_serial")
    p, _ = _random_bed_case("bed2D_parallel")
    solver(s)
    run(["decomposePar"], p, "log.decomposePar")
    run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", ARGS.solver,
         "-parallel"], p, "log.pcddFoam")
    run(["reconstructPar", "-latestTime"], p, "log.reconstructPar")
    t = latest_time(s)
    dps, dpp = mean_inlet_pressure(s, t, 4, 48, 1), mean_inlet_pressure(p, t, 4, 48, 1)
    rel = abs(dps - dpp) / abs(dps)
    print("pressure drop serial %.10f Pa, np 2 %.10f Pa, rel %.2e" % (dps, dpp, rel))
    fs, fp = _conservation_rows(s)[-1], _conservation_rows(p)[-1]
    relf = abs(fs[2] - fp[2]) / abs(fs[2])
    print("drag on the bed serial %.10e N, np 2 %.10e N, rel %.2e" % (fs[2], fp[2], relf))
    if rel > 1e-8 or relf > 1e-8:
        fail("parallel run differs from serial")
    print("PASS")


def check_random_bed3d_parallel():
    """3D random bed (spheres straddle cells and the processor boundary): np 2 = serial."""
    rnd = random.Random(17)
    d = 200e-6
    parts = [(d / 2 + rnd.random() * (2e-3 - d), 3e-3 + rnd.random() * 6e-3,
              d / 2 + rnd.random() * (2e-3 - d), d) for _ in range(3000)]
    runs = []
    for name in ("bed3D_serial", "bed3D_parallel"):
        c = case("bed3D", name)
        write_particles(os.path.join(c, "constant", "particles.dat"), parts)
        block_mesh(c)
        runs.append(c)
    s, p = runs
    solver(s)
    run(["decomposePar"], p, "log.decomposePar")
    run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", ARGS.solver,
         "-parallel"], p, "log.pcddFoam")
    run(["reconstructPar", "-latestTime"], p, "log.reconstructPar")
    t = latest_time(s)
    dps, dpp = mean_inlet_pressure(s, t, 2, 12, 2), mean_inlet_pressure(p, t, 2, 12, 2)
    fs, fp = _conservation_rows(s)[-1], _conservation_rows(p)[-1]
    rel, relf = abs(dps - dpp) / abs(dps), abs(fs[2] - fp[2]) / abs(fs[2])
    relv = abs(fs[-2] - fp[-2]) / fs[-2]
    print("3D pressure drop serial %.10f Pa, np 2 %.10f Pa, rel %.2e; drag rel %.2e; "
          "solid volume from porosity rel %.2e" % (dps, dpp, rel, relf, relv))
    if rel > 1e-8 or relf > 1e-8 or relv > 1e-12:
        fail("parallel 3D run differs from serial")
    print("PASS")


# Bad input: (what to change in the channel case, text the error must contain).
BAD = {
    "unknownDragLaw": ("pcddProperties", "dragModel SchillerNaumann;", "dragModel NoSuchLaw;",
                       ["dragModel", "NoSuchLaw", "Ergun", "WenYu", "pcddProperties"]),
    "missingDragModel": ("pcddProperties", "dragModel SchillerNaumann;", "",
                         ["dragModel", "pcddProperties"]),
    "missingSlabThickness": ("pcddProperties", "slabThickness 1e-3;", "",
                             ["slabThickness", "pcddProperties"]),
    "negativeSlabThickness": ("pcddProperties", "slabThickness 1e-3;", "slabThickness -1;",
                              ["slabThickness"]),
    "badParticleSourceType": ("pcddProperties", "particleSource { type none; }",
                              "particleSource { type lammps; }", ["type", "lammps", "valid: file | inProcess | none | socket"]),
    "missingParticleFile": ("pcddProperties", "particleSource { type none; }",
                            'particleSource { type file; file "constant/nothere.dat"; }',
                            ["nothere.dat", "cannot open"]),
    "badParticleColumns": ("particles", "0.01 0.005 0.0005 0 0 0\n", None,
                           ["particles.dat:2", "7 columns"]),
    "badParticleNumber": ("particles", "0.01 0.005 0.0005 0 0 0 5e-5x\n", None,
                          ["particles.dat:2", "'d'"]),
    "negativeDiameter": ("particles", "0.01 0.005 0.0005 0 0 0 -5e-5\n", None,
                         ["particles.dat:2", "diameter"]),
    "badPorosityOption": ("pcddProperties", "dragModel SchillerNaumann;",
                          "dragModel SchillerNaumann; SchillerNaumannCoeffs { porosity cellular; }",
                          ["porosity", "cellular", "cell kernel"]),
    "kernelPorosityWithoutH": ("particles", "0.01 0.005 0.0005 0 0 0 5e-5\n",
                               "SchillerNaumannCoeffs { porosity kernel; lambda 1; }",
                               ["'h'", "SchillerNaumannCoeffs"]),
    "kernelPorosityLambdaAndFill": ("particles", "0.01 0.005 0.0005 0 0 0 5e-5\n",
                                    "SchillerNaumannCoeffs { porosity kernel; h 1e-4; "
                                    "lambda 1; fillingRatio 0.5; }",
                                    ["'lambda'", "'fillingRatio'"]),
    "kernelNegativeH": ("particles", "0.01 0.005 0.0005 0 0 0 5e-5\n",
                        "SchillerNaumannCoeffs { porosity kernel; h -1e-4; lambda 1; }",
                        ["h", "SchillerNaumannCoeffs"]),
    "badMomentumInterpolation": ("pcddProperties", "dragModel SchillerNaumann;",
                                 "dragModel SchillerNaumann; momentumInterpolation cubic;",
                                 ["momentumInterpolation", "cubic", "seriesResistance linear"]),
    "alphaMinOutOfRange": ("pcddProperties", "dragModel SchillerNaumann;",
                           "dragModel SchillerNaumann; alphaMin 1.5;", ["alphaMin", "(0, 1)"]),
    "misspeltTopLevelEntry": ("pcddProperties", "dragModel SchillerNaumann;",
                              "dragModel SchillerNaumann; logIntervall 1;",
                              ["unknown entry 'logIntervall'", "pcddProperties", "logInterval"]),
    "misspeltCoeffsEntry": ("pcddProperties", "dragModel SchillerNaumann;",
                            "dragModel SchillerNaumann; SchillerNaumannCoeffs { porosty kernel; }",
                            ["unknown entry 'porosty'", "SchillerNaumannCoeffs", "porosity"]),
    "unknownDragCoefficient": ("pcddProperties", "dragModel SchillerNaumann;",
                               "dragModel Gidaspow; GidaspowCoeffs { switchPorosty 0.7; }",
                               ["unknown entry 'switchPorosty'", "GidaspowCoeffs", "switchPorosity"]),
    "dragCoefficientOutOfRange": ("pcddProperties", "dragModel SchillerNaumann;",
                                  "dragModel Gidaspow; GidaspowCoeffs { switchPorosity 1.5; }",
                                  ["'switchPorosity'", "GidaspowCoeffs", "Gidaspow", "(0, 1]", "1.5"]),
    "misspeltParticleSourceEntryNone": ("pcddProperties", "particleSource { type none; }",
                                        'particleSource { type none; file "constant/particles.dat"; }',
                                        ["unknown entry 'file'", "particleSource", "(known: type)"]),
    "misspeltParticleSourceEntryFile": ("pcddProperties", "particleSource { type none; }",
                                        'particleSource { type file; file "constant/nothere.dat"; '
                                        'fiel "constant/particles.dat"; }',
                                        ["unknown entry 'fiel'", "particleSource", "file"]),
    "misspeltParticleSourceEntrySocket": ("pcddProperties", "particleSource { type none; }",
                                          'particleSource { type socket; endpoint "tcp:127.0.0.1:0"; '
                                          'writeEndpiont "coupling.endpoint"; }',
                                          ["unknown entry 'writeEndpiont'", "particleSource",
                                           "writeEndpoint connectTimeout readTimeout"]),
    "misspeltParticleSourceEntryInProcess": ("pcddProperties", "particleSource { type none; }",
                                             'particleSource { type inProcess; demInput "in.dem"; '
                                             'demLogg "log.dem"; }',
                                             ["unknown entry 'demLogg'", "particleSource",
                                              "demInput demLog demScreen demVariables"]),
    "logIntervalZero": ("pcddProperties", "dragModel SchillerNaumann;",
                        "dragModel SchillerNaumann; logInterval 0;",
                        ["logInterval", "positive number of gas steps", "got 0"]),
    "missingRho": ("transportProperties", "rho             1.28;", "",
                   ["rho", "transportProperties"]),
}


def check_bad(name):
    what, old, new, needles = BAD[name]
    c = case("channel", "bad_" + name)
    props = os.path.join(c, "constant", "pcddProperties")
    if what == "particles":
        # A particle file whose line 2 is `old`; pcddProperties points at it.
        with open(os.path.join(c, "constant", "particles.dat"), "w") as f:
            f.write("# x y z vx vy vz d\n" + old)
        s = open(props).read().replace("particleSource  { type none; }",
                                       'particleSource { type file; file "constant/particles.dat"; }')
        if new:
            s += new + "\n"
        open(props, "w").write(s)
    else:
        path = os.path.join(c, "constant", what)
        s = open(path).read()
        pattern = r"\s+".join(re.escape(w) for w in old.split())
        if not re.search(pattern, s):
            fail("test set-up: '%s' not in %s" % (old, path))
        open(path, "w").write(re.sub(pattern, lambda m: new, s, count=1))
    block_mesh(c)
    rc, out = solver(c, expect_ok=False)
    print("\n".join(l for l in out.splitlines() if l.strip())[-1500:])
    if rc == 0:
        fail("pcddFoam accepted bad input '%s'" % name)
    missing = [n for n in needles if n not in out]
    if missing:
        fail("error message does not name %s" % missing)
    if "FOAM FATAL" not in out:
        fail("not an OpenFOAM fatal error")
    written = [n for n in os.listdir(c) if n not in ("0",) and re.match(r"^[0-9.eE+-]+$", n)]
    if os.path.exists(os.path.join(c, "postProcessing")):
        written.append("postProcessing")
    if written:
        fail("%s written despite the error" % written)
    print("PASS (exit %d)" % rc)


CHECKS = {
    "channel_vs_pimpleFoam": check_channel_vs_pimpleFoam,
    "channel_poiseuille": check_channel_poiseuille,
    "bed3D_Ergun": lambda: check_bed3d("Ergun", ergun_dpdl),
    "bed3D_WenYu": lambda: check_bed3d("WenYu", wen_yu_dpdl),
    "bed3D_GidaspowSwitch": check_bed3d_gidaspow_switch,
    "bed2D_Ergun": check_bed2d_ergun,
    "bed2D_kernel": check_bed2d_kernel,
    "randomBed_conservation": check_random_bed_conservation,
    "log_interval": check_log_interval,
    "randomBed_parallel": check_random_bed_parallel,
    "randomBed3D_parallel": check_random_bed3d_parallel,
}
CHECKS.update({"bad_" + n: (lambda n=n: check_bad(n)) for n in BAD})


def main():
    global ARGS
    ap = argparse.ArgumentParser()
    ap.add_argument("--solver", required=True)
    ap.add_argument("--cases", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--list", action="store_true")
    ap.add_argument("check", nargs="?")
    ARGS = ap.parse_args()
    if ARGS.list:
        print(";".join(sorted(CHECKS)))
        return
    if ARGS.check not in CHECKS:
        fail("unknown check '%s'; known: %s" % (ARGS.check, " ".join(sorted(CHECKS))))
    ARGS.solver = os.path.abspath(ARGS.solver)
    ARGS.work = os.path.abspath(ARGS.work)
    os.makedirs(ARGS.work, exist_ok=True)
    CHECKS[ARGS.check]()


if __name__ == "__main__":
    main()
