#!/usr/bin/python3
"""locosim — design of the reference induction traction motor and its inverter limits.

Owns: the derivation of one consistent set of per-phase T-equivalent-circuit parameters
(R1, L1σ, Lm, R2', L2σ, pole pairs), the rated air-gap flux, the inverter's phase-voltage
and current limits, from the reference locomotive's ratings (SPEC §6: Co-Co, 2900 kW,
1.067 m wheels, 600 kN starting, 520 kN continuous at 20 km/h, gear 85:16), and the
checks that the set meets them. It prints the parameters, the rated point, the starting
point and a table by speed (docs/induction_motor.md pastes that output).

The circuit is solved here from its own phasor equations (impedances at slip s); nothing
is shared with src/powertrain/induction_motor.cpp, so the two can check each other.

Usage: scripts/design_induction_motor.py      (no arguments; exit status 1 if a check fails)
"""

import cmath
import math
import sys

# --- Ratings of the locomotive (SPEC §3, §6) -------------------------------------------
P_MAX_W = 2900e3            # maximum traction power at the rail
AXLES = 6
WHEEL_RADIUS_M = 1.067 / 2
TE_START_N = 600e3          # starting tractive effort
TE_CONT_N = 520e3           # continuous tractive effort ...
V_CONT_KMH = 20.0           # ... at this speed
K_F = 10e3                  # (6.4): notch-8 line F = TE_max - k_f·v [N/(m/s)]
GEAR = 85.0 / 16.0          # motor speed / axle speed
GEAR_EFF = 0.98
POLE_PAIRS = 2              # 4-pole machine

# --- Design choices ----------------------------------------------------------------------
RATED_SLIP_HZ = 1.0         # slip frequency at the continuous rating
PULLOUT_RATIO = 2.5         # pull-out torque at rated flux / rated torque
R1_OVER_R2 = 0.8            # stator / rotor resistance
MAG_FRACTION = 1.0 / 3.0    # magnetising current / stator current at the rated point
LEAKAGE_SPLIT = 1.0         # L1σ / L2σ
V_CLASS_PHASE = 1300.0      # inverter voltage class, phase rms (2250 V line)
MARGIN = 1.15               # pull-out power at the voltage limit / power demand ...
TOP_KMH = 110.0             # ... up to this speed
CURRENT_MARGIN = 1.08       # current limit / current for the starting effort, at least
CURRENT_STEP_A = 50.0       # the current limit is rounded up to a multiple of this

KMH = 1.0 / 3.6


# --- Mechanics ---------------------------------------------------------------------------
def motor_speed(v_kmh):
    """Rotor speed [rad/s, mechanical] at road speed v [km/h]."""
    return v_kmh * KMH / WHEEL_RADIUS_M * GEAR


def motor_torque(rail_force_per_axle_n):
    """Motor shaft torque [N·m] that gives this force at one axle's wheels."""
    return rail_force_per_axle_n * WHEEL_RADIUS_M / (GEAR * GEAR_EFF)


def demand_force(v_kmh):
    """Notch-8 tractive effort at the rail, whole locomotive [N] ((6.4)/(6.5))."""
    v = v_kmh * KMH
    line = TE_START_N - K_F * v
    return line if v <= 0.0 else min(line, P_MAX_W / v)


# --- The per-phase circuit (rms phasors, phase voltage) ------------------------------------
class Circuit:
    def __init__(self, r1, l1, lm, r2, l2, p=POLE_PAIRS):
        self.r1, self.l1, self.lm, self.r2, self.l2, self.p = r1, l1, lm, r2, l2, p

    def rotor_impedance(self, ws, w2):
        """R2'/s + jX2' with s = w2/ws; None at zero slip (open rotor branch)."""
        if w2 == 0.0:
            return None
        return self.r2 * ws / w2 + 1j * ws * self.l2

    def from_emf(self, e, ws, w2):
        """Operating point for air-gap EMF phasor e (ws > 0)."""
        z2 = self.rotor_impedance(ws, w2)
        i2 = 0j if z2 is None else e / z2
        im = e / (1j * ws * self.lm)
        i1 = im + i2
        v = e + (self.r1 + 1j * ws * self.l1) * i1
        return self._point(v, i1, i2, im, e, ws, w2)

    def at_flux(self, psi, ws, w2):
        """Operating point at air-gap flux linkage psi [V·s rms] (E = jω_s·Ψ)."""
        return self.from_emf(1j * ws * psi, ws, w2)

    def at_voltage(self, v, ws, w2):
        """Operating point on stator phase voltage v [V rms] (ws > 0)."""
        z1 = self.r1 + 1j * ws * self.l1
        zm = 1j * ws * self.lm
        z2 = self.rotor_impedance(ws, w2)
        zp = zm if z2 is None else zm * z2 / (zm + z2)
        i1 = v / (z1 + zp)
        e = v - z1 * i1
        return self.from_emf(e, ws, w2)

    def _point(self, v, i1, i2, im, e, ws, w2):
        p_ag = 0.0 if w2 == 0.0 else 3.0 * abs(i2) ** 2 * self.r2 * ws / w2   # air-gap power
        torque = p_ag / (ws / self.p)
        wm = (ws - w2) / self.p
        p_in = 3.0 * (v * i1.conjugate()).real
        return {
            "V": abs(v), "I1": abs(i1), "I2": abs(i2), "Im": abs(im), "E": abs(e),
            "psi": abs(e) / ws, "T": torque, "P_ag": p_ag, "P_shaft": torque * wm,
            "P_in": p_in, "pf": p_in / (3.0 * abs(v) * abs(i1)), "f": ws / (2 * math.pi),
            "w2": w2, "s": w2 / ws, "wm": wm,
        }


def bisect(f, lo, hi, tol=1e-12, n=200):
    """Root of f on [lo, hi] (f(lo), f(hi) of opposite signs)."""
    flo = f(lo)
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
        if hi - lo < tol * max(1.0, abs(hi)):
            break
    return 0.5 * (lo + hi)


# --- Operation under the inverter's limits --------------------------------------------------
def limited_point(c, psi_rated, v_max, wm, w2):
    """The motor at rotor speed wm and slip frequency w2 with the flux at rated or lower,
    as far as the voltage limit allows (field weakening)."""
    ws = c.p * wm + w2
    op = c.at_flux(psi_rated, ws, w2)
    if op["V"] > v_max:
        op = c.at_flux(psi_rated * v_max / op["V"], ws, w2)
    return op


def pullout(c, psi_rated, v_max, wm, w2_hi=150.0):
    """Largest torque the motor gives at rotor speed wm within rated flux and v_max (the
    inverter free to choose the stator frequency): a scan of ω2, then golden-section."""
    n = 3000
    grid = [w2_hi * (k + 1) / n for k in range(n)]
    ts = [limited_point(c, psi_rated, v_max, wm, w2)["T"] for w2 in grid]
    k = max(range(n), key=lambda i: ts[i])
    a, b = grid[max(k - 1, 0)] if k > 0 else 1e-6, grid[min(k + 1, n - 1)]
    g = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(100):
        x1, x2 = b - g * (b - a), a + g * (b - a)
        if limited_point(c, psi_rated, v_max, wm, x1)["T"] > limited_point(c, psi_rated, v_max, wm, x2)["T"]:
            b = x2
        else:
            a = x1
    return limited_point(c, psi_rated, v_max, wm, 0.5 * (a + b))


def operating_point(c, psi_rated, v_max, wm, torque):
    """Stable-side operating point giving `torque` at rotor speed wm, or None above pull-out."""
    k = pullout(c, psi_rated, v_max, wm)
    if torque > k["T"]:
        return None
    w2 = bisect(lambda w2: limited_point(c, psi_rated, v_max, wm, w2)["T"] - torque, 1e-9, k["w2"])
    return limited_point(c, psi_rated, v_max, wm, w2)


def margin_at(c, psi, v_max, v_kmh):
    """Pull-out power at the rail / power demand at the rail, per axle, at v_kmh."""
    wm = motor_speed(v_kmh)
    t_demand = motor_torque(demand_force(v_kmh) / AXLES)
    return pullout(c, psi, v_max, wm)["T"] / t_demand


def voltage_at_rated_flux(c, psi, v_kmh):
    """Phase voltage needed at rated flux for the demand torque at v_kmh (no voltage limit)."""
    wm = motor_speed(v_kmh)
    t = motor_torque(demand_force(v_kmh) / AXLES)
    w2k = c.r2 / c.l2
    w2 = bisect(lambda w2: c.at_flux(psi, c.p * wm + w2, w2)["T"] - t, 1e-9, w2k)
    return c.at_flux(psi, c.p * wm + w2, w2)


def base_speed(c, psi, v_max):
    """Speed [km/h] at which the voltage at rated flux under the demand reaches v_max."""
    return bisect(lambda v: voltage_at_rated_flux(c, psi, v)["V"] - v_max, 25.0, 80.0, tol=1e-9)


# --- Derivation ----------------------------------------------------------------------------
def design_for_flux(psi, t_rated, w2_rated, w2_k):
    """Unrounded parameters for air-gap flux psi (all impedances scale with psi²)."""
    p = POLE_PAIRS
    t_k = PULLOUT_RATIO * t_rated
    l2 = 3.0 * p * psi ** 2 / (2.0 * t_k)        # T_k = 3pΨ²/(2L2σ)
    r2 = w2_k * l2                                # ω2_k = R2'/L2σ
    l1 = LEAKAGE_SPLIT * l2
    r1 = R1_OVER_R2 * r2
    # Magnetising current a = Ψ/Lm (in phase with Ψ), rotor current I2 = x + jy (x along Ψ):
    # a = MAG_FRACTION·|a + I2|  →  (1/f² − 1)a² − 2ax − |I2|² = 0.
    i2 = 1j * w2_rated * psi / (r2 + 1j * w2_rated * l2)
    x, m2 = i2.real, abs(i2) ** 2
    q = 1.0 / MAG_FRACTION ** 2 - 1.0
    a = (2.0 * x + math.sqrt(4.0 * x * x + 4.0 * q * m2)) / (2.0 * q)
    lm = psi / a
    return Circuit(r1, l1, lm, r2, l2)


def round_to(x, step):
    return round(x / step) * step


def main():
    out = print
    checks = []

    def check(ok, text):
        checks.append((ok, text))

    # 1. The continuous rating at the motor.
    v_r = V_CONT_KMH
    f_axle = TE_CONT_N / AXLES
    t_axle = f_axle * WHEEL_RADIUS_M
    t_rated = motor_torque(f_axle)
    wm_rated = motor_speed(v_r)
    # 2. Slip frequency and pull-out at constant flux (Kloss, exact at constant Ψ).
    w2_rated = 2.0 * math.pi * RATED_SLIP_HZ
    # T/T_k = 2/(x + 1/x) = 1/PULLOUT_RATIO  ->  x + 1/x = 2·PULLOUT_RATIO, the root below 1:
    x_k = PULLOUT_RATIO - math.sqrt(PULLOUT_RATIO ** 2 - 1.0)
    w2_k = w2_rated / x_k

    out("locosim induction motor design (scripts/design_induction_motor.py)")
    out("")
    out("1. Continuous rating at the motor")
    out(f"   {TE_CONT_N/1e3:.0f} kN at {v_r:.0f} km/h -> {f_axle/1e3:.2f} kN per axle -> "
        f"{t_axle/1e3:.2f} kN*m at the axle")
    out(f"   motor torque {t_axle:.1f}/({GEAR:.4f}*{GEAR_EFF}) = {t_rated:.0f} N*m at "
        f"{wm_rated*60/(2*math.pi):.1f} rpm ({wm_rated:.2f} rad/s), {t_rated*wm_rated/1e3:.1f} kW shaft")
    out(f"2. Rated slip frequency {RATED_SLIP_HZ} Hz = {w2_rated:.3f} rad/s; pull-out at rated flux "
        f"{PULLOUT_RATIO} x rated = {PULLOUT_RATIO*t_rated:.0f} N*m")
    out(f"   Kloss at constant flux T/T_k = 2/(x + 1/x) = {1/PULLOUT_RATIO:.2f} -> x = {x_k:.4f}, "
        f"w2_k = R2'/L2s = {w2_k:.2f} rad/s")

    # 3. Voltage level. Every impedance scales with Ψ², voltages with Ψ, currents with 1/Ψ:
    # the torque-speed behaviour depends on V_max/Ψ only. Find the lowest base speed (the
    # highest Ψ for a given V_max) that keeps the pull-out margin at TOP_KMH, then scale to
    # the inverter's voltage class.
    unit = design_for_flux(1.0, t_rated, w2_rated, w2_k)

    def margin_for_base(vb):
        vmax_per_flux = voltage_at_rated_flux(unit, 1.0, vb)["V"]
        return margin_at(unit, 1.0, vmax_per_flux, TOP_KMH) - MARGIN

    vb_min = bisect(margin_for_base, 30.0, 70.0, tol=1e-7)
    v_per_flux = voltage_at_rated_flux(unit, 1.0, vb_min)["V"]
    psi_exact = V_CLASS_PHASE / v_per_flux
    psi = round_to(psi_exact, 0.1)
    out(f"3. Pull-out power at the voltage limit >= {MARGIN} x demand up to {TOP_KMH:.0f} km/h needs a base "
        f"speed >= {vb_min:.2f} km/h (V_max/Psi >= {v_per_flux:.1f} V/(V*s))")
    out(f"   inverter class {V_CLASS_PHASE:.0f} V phase -> rated flux Psi = {psi_exact:.3f} V*s, "
        f"rounded to {psi:.1f} V*s")

    exact = design_for_flux(psi, t_rated, w2_rated, w2_k)
    out(f"4. Circuit at Psi = {psi:.1f} V*s (unrounded -> rounded):")
    out(f"   L2s = 3p*Psi^2/(2*T_k)     = {exact.l2*1e3:.3f} mH")
    out(f"   R2' = w2_k*L2s             = {exact.r2:.4f} Ohm")
    out(f"   L1s = L2s, R1 = {R1_OVER_R2}*R2'    = {exact.l1*1e3:.3f} mH, {exact.r1:.4f} Ohm")
    out(f"   Lm: Im = I1/3 at rated     = {exact.lm*1e3:.2f} mH")
    l2 = round_to(exact.l2, 1e-4)
    r2 = round_to(exact.r2, 1e-3)
    c = Circuit(round_to(R1_OVER_R2 * r2, 1e-3), LEAKAGE_SPLIT * l2, round_to(exact.lm, 1e-3), r2, l2)

    # 5. Inverter limits for the rounded set.
    v_max = V_CLASS_PHASE
    while margin_at(c, psi, v_max, TOP_KMH) < MARGIN:
        v_max += 10.0
    t_start = motor_torque(TE_START_N / AXLES)
    w2_start = bisect(lambda w2: c.at_flux(psi, w2, w2)["T"] - t_start, 1e-9, c.r2 / c.l2)
    start = c.at_flux(psi, w2_start, w2_start)
    i_max = math.ceil(CURRENT_MARGIN * start["I1"] / CURRENT_STEP_A) * CURRENT_STEP_A
    if v_max != V_CLASS_PHASE:
        out(f"5. With the rounded set the margin at {TOP_KMH:.0f} km/h needs V_max = {v_max:.0f} V phase "
            f"(the {V_CLASS_PHASE:.0f} V class gives {margin_at(c, psi, V_CLASS_PHASE, TOP_KMH):.3f})")
    else:
        out(f"5. With the rounded set V_max = {v_max:.0f} V phase keeps the margin")
    out(f"   current limit: >= {CURRENT_MARGIN} x the {start['I1']:.0f} A of the starting effort, "
        f"rounded up to {CURRENT_STEP_A:.0f} A -> {i_max:.0f} A")

    out("")
    out("Parameters (per phase, star, rms; rotor referred to the stator)")
    out(f"   pole pairs p           {c.p}")
    out(f"   R1                     {c.r1:.3f} Ohm")
    out(f"   L1s                    {c.l1*1e3:.1f} mH")
    out(f"   Lm                     {c.lm*1e3:.1f} mH")
    out(f"   R2'                    {c.r2:.3f} Ohm")
    out(f"   L2s                    {c.l2*1e3:.1f} mH")
    out(f"   rated air-gap flux     {psi:.1f} V*s")
    out(f"   gear ratio, efficiency {GEAR:.4f} (85:16), {GEAR_EFF}")
    out(f"   inverter limit         {v_max:.0f} V phase ({v_max*math.sqrt(3):.0f} V line), {i_max:.0f} A per motor")
    out(f"   w2_k = R2'/L2s         {c.r2/c.l2:.2f} rad/s ({c.r2/c.l2/(2*math.pi):.2f} Hz)")
    out(f"   T_k at rated flux      {3*c.p*psi**2/(2*c.l2):.0f} N*m")
    out(f"   rotor time constant    (L2s+Lm)/R2' = {(c.l2+c.lm)/c.r2*1e3:.0f} ms, L2s/R2' = {c.l2/c.r2*1e3:.1f} ms")

    # Rated point: rated flux, the slip frequency that gives the rated torque at 20 km/h.
    w2 = bisect(lambda w2: c.at_flux(psi, c.p * wm_rated + w2, w2)["T"] - t_rated, 1e-9, c.r2 / c.l2)
    r = c.at_flux(psi, c.p * wm_rated + w2, w2)
    out("")
    out(f"Rated point ({TE_CONT_N/1e3:.0f} kN at {v_r:.0f} km/h, rated flux)")
    out(f"   rotor speed            {r['wm']*60/(2*math.pi):.1f} rpm ({r['wm']:.3f} rad/s)")
    out(f"   stator voltage         {r['V']:.1f} V phase ({r['V']*math.sqrt(3):.0f} V line)")
    out(f"   stator frequency       {r['f']:.3f} Hz")
    out(f"   slip frequency, slip   {r['w2']/(2*math.pi):.3f} Hz ({r['w2']:.3f} rad/s), s = {r['s']:.4f}")
    out(f"   stator current         {r['I1']:.1f} A (magnetising {r['Im']:.1f} A, rotor {r['I2']:.1f} A)")
    out(f"   power factor           {r['pf']:.3f}")
    out(f"   efficiency             {r['P_shaft']/r['P_in']:.3f} (copper losses only)")
    out(f"   torque                 {r['T']:.0f} N*m")
    out(f"   shaft power            {r['P_shaft']/1e3:.1f} kW ({r['P_shaft']*GEAR_EFF*AXLES/1e3:.0f} kW at the rail, six axles)")
    check(abs(r["T"] - t_rated) < 1.0, "rated torque at rated flux")
    check(abs(r["w2"] / w2_rated - 1) < 0.03, "rated slip frequency within 3 % of 1 Hz")
    check(abs(r["Im"] / r["I1"] - MAG_FRACTION) < 0.02, "magnetising current about 1/3 of the stator current")
    check(abs(3 * c.p * psi ** 2 / (2 * c.l2) / t_rated - PULLOUT_RATIO) < 0.05, "pull-out at rated flux 2.5 x rated")
    check(r["I1"] <= i_max and r["V"] <= v_max, "rated point within the inverter limits")

    out("")
    out(f"Starting point ({TE_START_N/1e3:.0f} kN at standstill, rated flux)")
    out(f"   motor torque           {start['T']:.0f} N*m")
    out(f"   slip frequency         {start['w2']/(2*math.pi):.3f} Hz ({start['w2']:.3f} rad/s) = stator frequency")
    out(f"   stator current         {start['I1']:.1f} A")
    out(f"   stator voltage         {start['V']:.1f} V phase")
    check(start["I1"] <= i_max, "starting current within the current limit")

    vb = base_speed(c, psi, v_max)
    out("")
    b = voltage_at_rated_flux(c, psi, vb)
    out(f"Base speed (voltage at rated flux under the demand reaches {v_max:.0f} V): {vb:.2f} km/h")
    out(f"   rotor {b['wm']*60/(2*math.pi):.0f} rpm, stator {b['f']:.2f} Hz, slip frequency "
        f"{b['w2']/(2*math.pi):.3f} Hz, torque {b['T']:.0f} N*m, current {b['I1']:.1f} A")
    check(43.5 <= vb <= 45.5, "base speed about 44-45 km/h")

    out("")
    out("By speed: demand = notch-8 effort (6.4)/(6.5) per axle; V_psi = voltage needed at rated flux;")
    out("operating point within the limits (flux lowered where V_psi > V_max); T_k, P_k = pull-out")
    out("torque and power at the rail at that speed within rated flux and V_max (above base speed:")
    out("at the voltage limit)")
    hdr = (f"{'km/h':>5} {'rpm':>6} {'F kN':>6} {'P_d kW':>7} {'T_d N*m':>8} {'V_psi V':>8} "
           f"{'f Hz':>8} {'V V':>7} {'Psi':>5} {'f2 Hz':>6} {'I A':>6} {'T_k N*m':>8} {'P_k kW':>7} {'P_k/P_d':>7}")
    out(hdr)
    worst = float("inf")
    for v in range(0, 121, 10):
        wm = motor_speed(v)
        f_rail = demand_force(v)
        t_d = motor_torque(f_rail / AXLES)
        p_d = f_rail * v * KMH / AXLES
        if v == 0:
            need = start
        else:
            need = voltage_at_rated_flux(c, psi, v)
        op = start if v == 0 else operating_point(c, psi, v_max, wm, t_d)
        k = pullout(c, psi, v_max, wm)
        ratio = k["T"] / t_d
        p_k = k["T"] * wm * GEAR_EFF
        if 0 < v <= TOP_KMH:
            worst = min(worst, ratio)
        if op is None:
            cols = f"{'-':>8} {'-':>7} {'-':>5} {'-':>6} {'-':>6}"
        else:
            cols = (f"{op['f']:8.3f} {op['V']:7.1f} {op['psi']:5.2f} {op['w2']/(2*math.pi):6.3f} {op['I1']:6.1f}")
            if op["I1"] > i_max or op["V"] > v_max * (1 + 1e-9):
                check(False, f"operating point at {v} km/h within the limits")
        out(f"{v:5d} {wm*60/(2*math.pi):6.1f} {f_rail/1e3:6.1f} {p_d/1e3:7.1f} {t_d:8.0f} {need['V']:8.1f} "
            f"{cols} {k['T']:8.0f} {p_k/1e3:7.1f} {ratio:7.3f}")
    check(worst >= MARGIN, f"pull-out power >= {MARGIN} x demand up to {TOP_KMH:.0f} km/h (worst {worst:.3f})")

    out("")
    out("Checks")
    for ok, text in checks:
        out(f"   {'ok  ' if ok else 'FAIL'} {text}")
    return 0 if all(ok for ok, _ in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
