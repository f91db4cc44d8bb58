"""Rigid-block theories of the intrinsic domino-wave speed, the model types the paper cites
(its refs. 19-20 and van Leeuwen's 2010 train model), as our own implementations.

All three treat dominoes as rigid cuboids (H x T, sharp edges) that pivot on their front
bottom edge without slipping on the floor, and Coulomb friction mu between dominoes:

- single_collision: after Stronge (1987). The striker hits the upright next domino with
  restitution e (impulse with friction), and then has no further influence; the struck domino
  falls alone under gravity to the next impact. A wave needs the impact angle to lie past the
  struck domino's tipping angle, so it fails at narrow spacings.
- cooperative: after Stronge & Shu (1988). The striker stays in contact (fully inelastic) and
  keeps pushing the struck domino until that one hits the next: a train of two.
- rigid_train: after van Leeuwen (Am. J. Phys. 78, 2010). Every toppled domino stays leaning on
  the one in front (fully inelastic), so the whole train behind the front moves with one degree
  of freedom; we keep `train` dominoes behind the front (the far ones barely move).

Each leaning contact (the top front edge of domino k+1 on the rear face of domino k) obeys
H sin(theta_(k+1) - theta_k) = p cos(theta_k) - T (p = pitch). Between impacts the front angle
phi obeys phi'' = alpha(phi) + beta(phi) phi'^2 (from Newton-Euler for every domino with the
normal forces as unknowns, friction opposing the sliding), which is linear in E = phi'^2; an
impact maps the front's spin linearly onto the new front's. So the steady state is the fixed
point of a linear map, found without iterating, and the speed is pitch / (time between impacts).
Units: SI. numpy only.
"""
import math

import numpy as np

G = 9.81


class Row:
    """Rigid cuboid dominoes: height H, thickness T, width W, density rho, gap s*T."""

    def __init__(self, s, H=0.0432, T=0.0077, W=0.0219, rho=631.0, mu=0.11, g=G):
        self.s, self.H, self.T, self.mu, self.g = s, H, T, mu, g
        self.lam = s * T
        self.p = (s + 1.0) * T
        self.m = rho * H * T * W
        self.I = self.m * (H * H + T * T) / 3.0  # about the pivot edge
        if self.lam >= H:
            raise ValueError("spacing: the gap %.4g m is not below the height %.4g m" % (self.lam, H))
        self.phi_c = math.asin(self.lam / H)  # front angle at the next impact

    # geometry -------------------------------------------------------------------------------
    def behind(self, th_f):
        """Angle of the domino leaning on one at angle th_f."""
        a = (self.p * math.cos(th_f) - self.T) / self.H
        return th_f + math.asin(max(-1.0, min(1.0, a)))

    def chain(self, phi, n):
        """Angles of the front (phi) and the n dominoes behind it."""
        th = [phi]
        for _ in range(n):
            th.append(self.behind(th[-1]))
        return th

    def rates(self, th):
        """J_k = d theta_k / d phi and L_k = d2 theta_k / d phi2 along the chain."""
        p, H = self.p, self.H
        J, L = [1.0], [0.0]
        for k in range(len(th) - 1):
            f, b = th[k], th[k + 1]
            d = b - f
            cd = math.cos(d)
            r = 1.0 - p * math.sin(f) / (H * cd)
            dr_df = -(p / H) * (math.cos(f) / cd - math.sin(f) * math.sin(d) / (cd * cd))
            dr_db = -(p / H) * math.sin(f) * math.sin(d) / (cd * cd)
            J.append(r * J[k])
            L.append(r * L[k] + (dr_df + dr_db * r) * J[k] * J[k])
        return np.array(J), np.array(L)

    def pivot(self, k):
        return np.array([-k * self.p, 0.0])  # domino k (0 = front) pivots on its front bottom edge

    @staticmethod
    def lever(F, r):
        """Generalized force on a rotation angle (positive: toppling towards +x) of a force F at
        r from the pivot."""
        return F[0] * r[1] - F[1] * r[0]

    @staticmethod
    def tangential(r):
        """Velocity of a point at r from the pivot per unit toppling rate."""
        return np.array([r[1], -r[0]])

    def contacts(self, th, J):
        """For each leaning contact k (domino k+1 on domino k): point, unit direction of the force
        on k+1 per unit normal force (normal plus friction opposing the sliding)."""
        out = []
        for k in range(len(th) - 1):
            Pb, Pf = self.pivot(k + 1), self.pivot(k)
            C = Pb + self.H * np.array([math.sin(th[k + 1]), math.cos(th[k + 1])])
            n = np.array([-math.cos(th[k]), math.sin(th[k])])  # from domino k towards k+1
            t = np.array([math.sin(th[k]), math.cos(th[k])])  # up the rear face of k
            slide = (J[k + 1] * self.tangential(C - Pb) - J[k] * self.tangential(C - Pf)).dot(t)
            out.append((C, n - self.mu * math.copysign(1.0, slide) * t if slide != 0 else n))
        return out

    def gravity(self, th, k):
        return self.m * self.g * (0.5 * self.H * math.sin(th) - 0.5 * self.T * math.cos(th))

    def system(self, th, J):
        """Matrix of I J_j x'' - sum_k A_jk N_k over unknowns [x'', N_0..N_(n-1)]."""
        n = len(th)
        M = np.zeros((n, n))
        M[:, 0] = self.I * J
        for k, (C, d) in enumerate(self.contacts(th, J)):
            # force N d on domino k+1, -N d on domino k
            M[k + 1, k + 1] -= self.lever(d, C - self.pivot(k + 1))
            M[k, k + 1] -= self.lever(-d, C - self.pivot(k))
        return M

    def accel(self, phi, n):
        """phi'' = alpha + beta phi'^2 for a front at phi with n dominoes leaning behind it;
        also the normal forces N = Na + Nb phi'^2."""
        th = self.chain(phi, n)
        J, L = self.rates(th)
        M = self.system(th, J)
        grav = np.array([self.gravity(a, k) for k, a in enumerate(th)])
        xa = np.linalg.solve(M, grav)
        xb = np.linalg.solve(M, -self.I * L)
        return xa[0], xb[0], xa[1:], xb[1:]

    # impacts --------------------------------------------------------------------------------
    def inelastic_impact(self, n_after):
        """Front spin just after / just before an impact that adds the struck domino to a
        train, keeping n_after dominoes behind the new front."""
        th_old = self.chain(self.phi_c, n_after)
        J_old, _ = self.rates(th_old)
        th = self.chain(0.0, n_after)
        J, _ = self.rates(th)
        M = self.system(th, J)
        before = np.zeros(n_after + 1)
        before[1:] = self.I * J_old[:n_after]  # per unit old front spin
        x = np.linalg.solve(M, before)
        return x[0], x[1:]

    def restitution_impact(self, e):
        """Single collision: struck spin just after / striker spin before, with restitution e
        on the normal relative velocity at the contact and friction opposing the sliding."""
        Pb, Pf = self.pivot(1), self.pivot(0)  # striker behind, struck upright in front
        C = Pb + self.H * np.array([math.sin(self.phi_c), math.cos(self.phi_c)])
        n = np.array([-1.0, 0.0])
        t = np.array([0.0, 1.0])
        slide = self.tangential(C - Pb).dot(t)  # the struck face is at rest
        d = n - self.mu * math.copysign(1.0, slide) * t  # force on the striker per unit impulse
        ub, uf = self.tangential(C - Pb), self.tangential(C - Pf)
        # unknowns: striker spin w_b, struck spin w_f, impulse P (striker spin before: 1)
        A = np.array([[self.I, 0.0, -self.lever(d, C - Pb)],
                      [0.0, self.I, self.lever(d, C - Pf)],
                      [ub.dot(n), -uf.dot(n), 0.0]])
        rhs = np.array([self.I, 0.0, -e * ub.dot(n)])
        wb, wf, P = np.linalg.solve(A, rhs)
        return wf, P


def _integrate(alpha, beta, phi, E0):
    """E = phi'^2 along phi from dE/dphi = 2 alpha + 2 beta E (trapezoidal in closed form per
    interval, exact for piecewise-linear coefficients to second order)."""
    E = np.empty_like(phi)
    E[0] = E0
    for i in range(len(phi) - 1):
        h = phi[i + 1] - phi[i]
        # implicit trapezoid on a linear ODE: solve for E[i+1]
        num = E[i] * (1.0 + h * beta[i]) + h * (alpha[i] + alpha[i + 1])
        E[i + 1] = num / (1.0 - h * beta[i + 1])
    return E


def _travel_time(phi, E):
    if np.any(E <= 0.0):
        return math.inf
    w = np.sqrt(E)
    return float(np.trapz(1.0 / w, phi))


def steady_speed(model, s, mu=0.11, e=0.54, train=25, n=801, **row):
    """Intrinsic speed (m/s) of a rigid-block model ('single_collision', 'cooperative' or
    'rigid_train') at gap s*T; nan when the model has no propagating steady state there."""
    r = Row(s, mu=mu, **row)
    phi = np.linspace(0.0, r.phi_c, n)
    if model == "single_collision":
        alpha = np.array([r.gravity(a, 0) / r.I for a in phi])
        beta = np.zeros_like(phi)
        kappa, P = r.restitution_impact(e)
        if P < 0.0:
            return math.nan
    else:
        behind = {"cooperative": 1, "rigid_train": train}[model]
        ab = [r.accel(a, behind) for a in phi]
        alpha = np.array([x[0] for x in ab])
        beta = np.array([x[1] for x in ab])
        kappa, P = r.inelastic_impact(behind)
        if np.any(P < 0.0):
            return math.nan
    # E_end = A E_start + B; steady state: E_start = kappa^2 E_end
    B = _integrate(alpha, beta, phi, 0.0)[-1]
    A = _integrate(alpha, beta, phi, 1.0)[-1] - B
    denom = 1.0 - kappa * kappa * A
    if denom <= 0.0:
        return math.nan
    E_end = B / denom
    if E_end <= 0.0:
        return math.nan
    E = _integrate(alpha, beta, phi, kappa * kappa * E_end)
    tau = _travel_time(phi, E)
    if not math.isfinite(tau):
        return math.nan
    if model != "single_collision":
        # the leaning contacts must push (N >= 0) all the way
        for a, Ei in zip(phi[:: max(1, n // 50)], E[:: max(1, n // 50)]):
            _, _, Na, Nb = r.accel(a, behind)
            if np.any(Na + Nb * Ei < -1e-9):
                return math.nan
    return r.p / tau


MODELS = {
    "single_collision": "single collision (after Stronge 1987)",
    "cooperative": "cooperative neighbours (after Stronge & Shu 1988)",
    "rigid_train": "rigid train (after van Leeuwen 2010)",
}


if __name__ == "__main__":
    for s in (0.5, 1.0, 1.8, 2.6, 3.5):
        print(s, ["%.4f" % steady_speed(m, s) for m in MODELS])
