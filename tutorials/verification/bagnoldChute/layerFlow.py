#!/usr/bin/python3
"""The flow of a uniform mu(I) layer down a slope, depth-resolved in one
dimension: the continuum equations the SPH solver discretises, reduced to a
layer of depth h that is uniform along the slope,

    rho du/dt = rho g sin(theta) + d tau/dz,  tau = eta(|du/dz|, p) du/dz,
    p = rho g cos(theta) (h - z),  u(0) = 0 (no-slip base),  tau(h) = 0,

with eta the regularised mu(I) viscosity of the tutorial (method.md eq 16):
eta = mu(I) p / sqrt(gammaDot^2 + alpha_r^2), I = d gammaDot / sqrt(p/rho_I).
Cells of equal depth, the stress on their faces, backward Euler in time with
the viscosity iterated to convergence at each step (the stiff viscosity of a
slowly sheared layer rules out an explicit step). It is the reference for
what no closed form gives: the approach of a layer started from rest to the
Bagnold profile, and the acceleration of a layer steeper than arctan mu_2,
whose friction tends to mu_2 only as I grows without bound.

    layerFlow.py THETA_DEG DEPTH END_TIME   print t, surface and mean speed
"""

import math
import sys


class Layer:
    """The depth-resolved mu(I) layer; the defaults are the tutorial's glass beads."""

    def __init__(self, theta, depth, cells=80, rho=1550.0, g=9.81, d=1.15e-3, rho_i=2500.0,
                 mu_s=math.tan(math.radians(20.9)), mu_2=math.tan(math.radians(32.76)), i0=0.279,
                 alpha_r=1e-6, u0=0.0, eta_max=math.inf):
        self.theta, self.h, self.n = theta, depth, cells
        self.rho, self.g, self.d, self.rho_i = rho, g, d, rho_i
        self.mu_s, self.mu_2, self.i0, self.alpha_r = mu_s, mu_2, i0, alpha_r
        self.eta_max = eta_max
        self.dz = depth / cells
        self.u = [u0] * cells
        # Pressure on the faces: face k is the bottom of cell k, face n the free surface.
        self.p_face = [rho * g * math.cos(theta) * (depth - k * self.dz) for k in range(cells + 1)]
        self.t = 0.0

    def viscosity(self, rate, p):
        """eta of eq 16 at strain rate rate and pressure p, capped at eta_max (viscosityCap)."""
        if p <= 0:
            return 0.0
        inertial = self.d * rate / math.sqrt(p / self.rho_i)
        mu = self.mu_s + (self.mu_2 - self.mu_s) * inertial / (self.i0 + inertial)
        return min(mu * p / math.sqrt(rate * rate + self.alpha_r * self.alpha_r), self.eta_max)

    def face_viscosities(self, u):
        """eta on faces 0 (the base, through the mirror -u_0) to n - 1; the surface face has none."""
        eta = []
        for k in range(self.n):
            below = -u[0] if k == 0 else u[k - 1]
            eta.append(self.viscosity(abs(u[k] - below) / self.dz, self.p_face[k]))
        return eta

    def step(self, dt, iterations=50, tolerance=1e-10):
        """Advance by dt (backward Euler, viscosity iterated on the new velocity)."""
        old = self.u
        new = list(old)
        force = self.g * math.sin(self.theta)
        for _ in range(iterations):
            eta = self.face_viscosities(new)
            # rho (u_k - old_k)/dt = rho g sin + (eta_{k+1} (u_{k+1} - u_k) - eta_k (u_k - u_{k-1}))/dz^2
            a, b, c, r = [], [], [], []
            s = dt / (self.rho * self.dz * self.dz)
            for k in range(self.n):
                lower = s * eta[k]
                upper = s * eta[k + 1] if k + 1 < self.n else 0.0
                diag = 1.0 + lower + upper
                if k == 0:
                    diag += lower  # the mirror -u_0 below the base
                    lower = 0.0
                a.append(-lower)
                b.append(diag)
                c.append(-upper)
                r.append(old[k] + dt * force)
            solved = thomas(a, b, c, r)
            change = max(abs(x - y) for x, y in zip(solved, new))
            new = solved
            if change <= tolerance * max(1e-12, max(abs(x) for x in new)):
                break
        self.u = new
        self.t += dt

    def surface_speed(self):
        """Speed of the top cell, extrapolated to the surface with the next one."""
        return 1.5 * self.u[-1] - 0.5 * self.u[-2]

    def mean_speed(self):
        """Depth-averaged speed."""
        return sum(self.u) / self.n


def thomas(a, b, c, r):
    """Solve the tridiagonal system a_k x_{k-1} + b_k x_k + c_k x_{k+1} = r_k."""
    n = len(b)
    cp, rp = [0.0] * n, [0.0] * n
    cp[0], rp[0] = c[0] / b[0], r[0] / b[0]
    for k in range(1, n):
        m = b[k] - a[k] * cp[k - 1]
        cp[k] = c[k] / m
        rp[k] = (r[k] - a[k] * rp[k - 1]) / m
    x = [0.0] * n
    x[-1] = rp[-1]
    for k in range(n - 2, -1, -1):
        x[k] = rp[k] - cp[k] * x[k + 1]
    return x


def history(theta, depth, end, dt=1e-3, every=0.1, **kwargs):
    """(t, surface speed, mean speed) every `every` seconds from rest to end."""
    layer = Layer(theta, depth, **kwargs)
    out = [(0.0, 0.0, 0.0)]
    steps = int(round(every / dt))
    while layer.t < end - 1e-12:
        for _ in range(steps):
            layer.step(dt)
        out.append((layer.t, layer.surface_speed(), layer.mean_speed()))
    return out


if __name__ == "__main__":
    theta_deg, h, end = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
    for t, us, um in history(math.radians(theta_deg), h, end):
        print("%.3f %.6f %.6f" % (t, us, um))
