#!/usr/bin/python3
"""The contact numbers of bench/dpmfoam/case/constant/kinematicCloudProperties, derived from
tutorials/microRiser/in.microRiser (linear spring-dashpot, k_n = 10 N/m, e = 0.9, absolute
damping gamma_n = 2 sqrt(m/2 k_n) |ln e| / sqrt(pi^2 + ln^2 e) for particle pairs and walls).

OpenFOAM v1912's pairSpringSliderDashpot / wallSpringSliderDashpot (src/lagrangian/intermediate/
submodels/Kinematic/CollisionModel/PairCollision) compute
    F_n = k_n delta^b - alpha sqrt(M k_n) delta^(1/4) (u . n),  k_n = (4/3) sqrt(R) E*
with pair R = d_A d_B / (2 (d_A + d_B)) = d/4, E* = E / (2 (1 - nu^2)), M = m/2, and wall
R = d/2, 1/E* = (1 - nu_p^2)/E_p + (1 - nu_w^2)/E_w, M = m. With b = 1 the spring is linear;
E is then the one number that sets k_n = 10 N/m. The dashpot keeps its delta^(1/4) factor (there
is no constant-coefficient dashpot in v1912), so the restitution depends on the impact speed:
alpha is chosen for in.microRiser's restitution at V_REF and the spread is printed.

usage: contact.py   (prints the values and the restitution at a few impact speeds)"""
import math

RHO, D, KN, E_PP, NU = 930.0, 54e-6, 10.0, 0.9, 0.35
V_REF = 0.1  # m/s, the impact speed at which the restitution is matched
MASS = RHO * math.pi / 6 * D ** 3


def linear_restitution(m_eff, k, gamma):
    """Restitution of a linear spring with a constant (absolute) dashpot."""
    zeta = gamma / (2 * math.sqrt(m_eff * k))
    return math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta))


def restitution(m_eff, k, alpha, v0, n=4000):
    """Restitution of OpenFOAM's dashpot alpha sqrt(M k) delta^(1/4) on a linear spring,
    integrated over one contact (n steps per undamped contact time)."""
    dt = math.pi * math.sqrt(m_eff / k) / n
    x, v = 0.0, v0
    while True:
        f = -k * x - alpha * math.sqrt(m_eff * k) * max(x, 0.0) ** 0.25 * v
        v += f / m_eff * dt
        x += v * dt
        if x <= 0.0:
            return -v / v0


def alpha_for(m_eff, k, e, v0):
    lo, hi = 0.0, 10.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if restitution(m_eff, k, mid, v0) > e:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def main():
    le = math.log(E_PP)
    gamma = 2 * math.sqrt(0.5 * MASS * KN) * (-le) / math.sqrt(math.pi ** 2 + le ** 2)
    e_pw = linear_restitution(MASS, KN, gamma)  # in.microRiser's wall: same gamma, full mass
    print(f"particle: d = {D:g} m, rho = {RHO:g} kg/m3, m = {MASS:.6g} kg")
    print(f"in.microRiser: k_n = {KN:g} N/m, gamma_n = {gamma:.6g} kg/s -> e = {E_PP:g} (pair), "
          f"{e_pw:.4f} (wall, m_eff = m); contact time pi sqrt(m/2 / k_n) = "
          f"{math.pi * math.sqrt(0.5 * MASS / KN):.4g} s")
    r_pair, r_wall = D / 4, D / 2
    e_star = KN / (4.0 / 3.0 * math.sqrt(r_pair))
    e_p = 2 * e_star * (1 - NU ** 2)
    e_star_w = KN / (4.0 / 3.0 * math.sqrt(r_wall))
    e_w = (1 - NU ** 2) / (1 / e_star_w - (1 - NU ** 2) / e_p)
    print(f"pair:  E* = {e_star:.6g} Pa -> youngsModulus {e_p:.8g}, poissonsRatio {NU:g}")
    print(f"wall:  E* = {e_star_w:.6g} Pa -> wall youngsModulus {e_w:.7g}, poissonsRatio {NU:g}")
    a_pp = alpha_for(0.5 * MASS, KN, E_PP, V_REF)
    a_pw = alpha_for(MASS, KN, e_pw, V_REF)
    print(f"alpha (e matched at {V_REF:g} m/s): pair {a_pp:.5g}, wall {a_pw:.5g}")
    for v in (0.01, 0.03, 0.1, 0.3, 1.0, 3.0):
        print(f"  impact {v:5g} m/s: e pair {restitution(0.5 * MASS, KN, a_pp, v):.3f}, "
              f"wall {restitution(MASS, KN, a_pw, v):.3f}")
    # Tangential: v1912 has k_t = 8 sqrt(R delta) G*, G* = G / (2 (2 - nu)), G = E / (2 (1 + nu)).
    g_star = e_p / (2 * (1 + NU)) / (2 * (2 - NU))
    delta = V_REF * math.sqrt(0.5 * MASS / KN)
    print(f"tangential: k_t = 8 sqrt(R delta) G* = {8 * math.sqrt(r_pair * delta) * g_star:.3g} N/m at the "
          f"peak overlap {delta:.3g} m of a {V_REF:g} m/s impact (in.microRiser: 2/7 k_n = {2 / 7 * KN:.4g} N/m)")
    # The move-collide sub-step: v1912 estimates a Hertz contact time and divides it by
    # collisionResolutionSteps N: dt = 5.429675 R (rho / (E* sqrt(U)))^0.4 / N, pair R = d/4,
    # U = 2 max|u_p| (the largest particle speed, doubled).
    for n in (225,):
        for u in (0.1, 0.3, 1.0):
            dt = 5.429675 * r_pair * (RHO / (e_star * math.sqrt(2 * u))) ** 0.4 / n
            print(f"  N = {n}: max particle speed {u:g} m/s -> sub-step {dt:.3g} s, "
                  f"{math.ceil(2e-6 / dt)} per gas step of 2e-6 s")


if __name__ == "__main__":
    main()
