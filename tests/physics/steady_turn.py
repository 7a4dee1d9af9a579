#!/usr/bin/python3
"""Independent figures for the REMUS 100 physics tests (numpy only, no code shared with the
simulator), written from the force equations in docs/vehicle-model.md. Prints the numbers that
tests/test_remus100_physics.cpp compares against.

1. Steady turn of the planar vehicle (W = B, z_g = 0, stern plane at zero): the vertical plane
   stays exactly at rest, and with u_dot = v_dot = r_dot = 0 the surge, sway and yaw equations
   close on (u, v, r). Diameter = 2 sqrt(u^2 + v^2) / r.
2. Linear stability of straight flight: the Jacobian of M^-1 f at (u0, 0, 0, 0, 0, theta = 0),
   eigenvalues of the sway-yaw and heave-pitch blocks.
"""
import numpy as np

m, W = 30.48, 306.0
X_ud, Y_vd, Y_rd, Z_wd, Z_qd, M_wd, M_qd, N_vd, N_rd = -0.93, -35.5, 1.93, -35.5, -1.93, -1.93, -4.88, 1.93, -4.88
I_yy = I_zz = 3.45
X_uu, X_wq, X_qq, X_vr, X_rr = -1.62, -35.5, -1.93, 35.5, -1.93
Y_vv, Y_rr, Y_uv, Y_ur, Y_uudr = -1310.0, 0.632, -28.6, 5.22, 9.64
Z_ww, Z_qq, Z_uw, Z_uq = -1310.0, -0.632, -28.6, -5.22
M_ww, M_qq, M_uw, M_uq = 3.18, -94.0, 24.0, -2.0
N_vv, N_rr, N_uv, N_ur, N_uudr = -3.18, -94.0, -24.0, -2.0, -6.15


def turn_residual(x, thrust, rudder):
    u, v, r = x
    return np.array([
        X_uu * u * abs(u) + (X_vr + m) * v * r + X_rr * r * r + thrust,
        Y_vv * v * abs(v) + Y_rr * r * abs(r) + Y_uv * u * v + (Y_ur - m) * u * r + Y_uudr * u * u * rudder,
        N_vv * v * abs(v) + N_rr * r * abs(r) + N_uv * u * v + N_ur * u * r + N_uudr * u * u * rudder,
    ])


def newton(f, x):
    for _ in range(100):
        fx = f(x)
        jac = np.empty((len(x), len(x)))
        for i in range(len(x)):
            dx = np.zeros(len(x))
            dx[i] = 1e-7
            jac[:, i] = (f(x + dx) - fx) / 1e-7
        x = x - np.linalg.solve(jac, fx)
        if np.max(np.abs(fx)) < 1e-13:
            break
    return x


def full_rhs(s, thrust, z_g, weight_minus_buoyancy):
    """d/dt of [u, v, w, q, r, theta] for the roll-free model, fins at zero."""
    u, v, w, q, r, th = s
    mzg = m * z_g
    f = np.array([
        -weight_minus_buoyancy * np.sin(th) + X_uu * u * abs(u) + (X_wq - m) * w * q + X_qq * q * q
        + (X_vr + m) * v * r + X_rr * r * r + thrust,
        Y_vv * v * abs(v) + Y_rr * r * abs(r) + Y_uv * u * v + (Y_ur - m) * u * r - mzg * q * r,
        weight_minus_buoyancy * np.cos(th) + Z_ww * w * abs(w) + Z_qq * q * abs(q) + Z_uw * u * w
        + (Z_uq + m) * u * q + mzg * q * q,
        -z_g * W * np.sin(th) + M_ww * w * abs(w) + M_qq * q * abs(q) + M_uq * u * q + M_uw * u * w
        + mzg * (v * r - w * q),
        N_vv * v * abs(v) + N_rr * r * abs(r) + N_uv * u * v + N_ur * u * r,
    ])
    mass = np.array([
        [m - X_ud, 0, 0, mzg, 0],
        [0, m - Y_vd, 0, 0, -Y_rd],
        [0, 0, m - Z_wd, -Z_qd, 0],
        [mzg, 0, -M_wd, I_yy - M_qd, 0],
        [0, -N_vd, 0, 0, I_zz - N_rd],
    ])
    return np.append(np.linalg.solve(mass, f), q)


print("1. steady turns, planar vehicle (W = B, z_g = 0)")
for thrust, rudder_deg in ((3.86, -30.0), (3.86, -15.0), (6.0, -30.0)):
    u, v, r = newton(lambda x: turn_residual(x, thrust, np.radians(rudder_deg)),
                     np.array([np.sqrt(thrust / -X_uu), 0.0, 0.0]))
    print(f"  T={thrust} N rudder={rudder_deg} deg: u={u:.6f} v={v:.6f} r={r:.6f} rad/s "
          f"({np.degrees(r):.4f} deg/s) diameter={2 * np.hypot(u, v) / abs(r):.4f} m")

print("2. linear stability of straight flight at T = 3.86 N (neutral buoyancy, z_g = 0.0196 m)")
u0 = np.sqrt(3.86 / -X_uu)
s0 = np.array([u0, 0, 0, 0, 0, 0.0])
jac = np.empty((6, 6))
for i in range(6):
    ds = np.zeros(6)
    ds[i] = 1e-7
    jac[:, i] = (full_rhs(s0 + ds, 3.86, 0.0196, 0.0) - full_rhs(s0 - ds, 3.86, 0.0196, 0.0)) / 2e-7
sway_yaw = jac[np.ix_([1, 4], [1, 4])]
heave_pitch = jac[np.ix_([0, 2, 3, 5], [0, 2, 3, 5])]
print(f"  sway-yaw eigenvalues: {np.sort(np.linalg.eigvals(sway_yaw).real)}")
print(f"  surge-heave-pitch eigenvalues: {np.sort_complex(np.linalg.eigvals(heave_pitch))}")

for thrust in (3.0, 3.86, 6.0):
    print(f"steady surge T={thrust}: {np.sqrt(thrust / -X_uu):.6f} m/s")
print(f"terminal rise speed at rest, B - W = 7 N: {np.sqrt(7.0 / 1310.0):.6f} m/s")
