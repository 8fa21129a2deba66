#!/usr/bin/env python3
"""Fit the second classic lobe (the "tail" lobe of `--specular-lobes 2`) to GGX's power-law tail.

Penumbra's first lobe is the mapping's k1 max(R.V, 0)^s1 (scenegraph/PhongMapping.h: s1 =
shininessFromRoughness(r), k1 = specularLobeScale(s1), in units of F0 E / pi; no N.L). The
second lobe adds k2 max(N.H, 0)^s2 (Blinn-Phong on the half vector) on top, the first lobe left
as it is. For each roughness r the target is what three.js r187's MeshStandardMaterial
evaluates for a direct light (BRDF_GGX in lights_physical_pars_fragment.glsl.js, Fresnel F
factored out as the mapping's F0 is):

    g = pi D_GGX(N.H) V_SmithCorrelated(N.L, N.V) N.L,  alpha = max(r, 0.045)^2,

along the normal view (V = N, so N.L = cos 2 theta_h and R.V = N.L), for half-vector angles
theta_h in [0, 40] degrees (N.L down to 0.17). GGX's tail falls off like a power of theta_h
(D ~ alpha^2 / theta_h^4) over orders of magnitude, so the fit minimises the mean squared
log ratio ln((k1 p1 + k2 p2) / g)^2 over that range: a least-squares fit of the radiance would
spend itself on the peak, which the first lobe already gives. (k2, s2) are found on a grid in
s2 (geometric) with a golden-section search in ln k2, then refined.

    scripts/fit-specular-tail.py                 # print the table (markdown)
    scripts/fit-specular-tail.py --write-shader shaders/common/specular_tail.glsl
    scripts/fit-specular-tail.py --plot-data DIR # curves for scripts/plot-specular-tail.gp

Plain python3 (no numpy). docs/materials.md, "Smooth metals: the tail lobe", has the derivation
and the table; tests/cpu/SpecularTailTest.cpp checks the shader's table against GGX.
"""
import argparse
import math
import os

ROUGHNESS_NODES = [i / 20 for i in range(21)]  # 0, 0.05, ..., 1
MAX_HALF_ANGLE = math.radians(40.0)
SAMPLES = 160
MAX_SHININESS = 8192.0


def ggx(r, theta_h):
    """three.js's BRDF_GGX / F times pi N.L at normal view, Penumbra's units (F0 E / pi)."""
    alpha = max(r, 0.045) ** 2
    a2 = alpha * alpha
    n_h = math.cos(theta_h)
    n_l = math.cos(2 * theta_h)
    n_v = 1.0
    if n_l <= 0:
        return 0.0
    d = a2 / (math.pi * (n_h * n_h * (a2 - 1) + 1) ** 2)
    gv = n_l * math.sqrt(a2 + (1 - a2) * n_v * n_v)
    gl = n_v * math.sqrt(a2 + (1 - a2) * n_l * n_l)
    vis = 0.5 / max(gv + gl, 1e-6)
    return math.pi * d * vis * n_l


def first_lobe(r):
    """scenegraph/PhongMapping.cpp: shininessFromRoughness and specularLobeScale."""
    r = min(max(r, 0.0), 1.0)
    alpha2 = (r * r) ** 2
    if alpha2 < 2 / (4 * MAX_SHININESS + 2):
        s = MAX_SHININESS
    else:
        s = min(max((2 / alpha2 - 2) / 4, 0.0), MAX_SHININESS)
    return s, (s + 0.5 if s < 1 else (s + 2) / 2)


def lobe(s, c):
    # pow(0, 0) = 1 as the shader's lobe; a cosine below 1e-300's reach is 0.
    return 1.0 if s == 0 else (c**s if c > 0 else 0.0)


def half_angles():
    return [(i + 0.5) / SAMPLES * MAX_HALF_ANGLE for i in range(SAMPLES)]


def curves(r, k2, s2):
    """(theta_h, GGX, one lobe, two lobes) along the normal view."""
    s1, k1 = first_lobe(r)
    out = []
    for t in half_angles():
        one = k1 * lobe(s1, math.cos(2 * t))
        out.append((t, ggx(r, t), one, one + k2 * lobe(s2, math.cos(t))))
    return out


def log_errors(r, k2, s2):
    """rms and max of |ln(two lobes / GGX)| over the range, and the first half angle (degrees)
    from which one lobe alone stays below a tenth of GGX (None: it never does)."""
    two, dark_from = [], None
    for t, g, p1, p2 in curves(r, k2, s2):
        two.append(math.log(p2 / g))
        if p1 < 0.1 * g and dark_from is None:
            dark_from = math.degrees(t)
        elif p1 >= 0.1 * g:
            dark_from = None
    return math.sqrt(sum(x * x for x in two) / len(two)), max(map(abs, two)), dark_from


def fit(r):
    s1, k1 = first_lobe(r)
    ts = half_angles()
    g = [ggx(r, t) for t in ts]
    p1 = [k1 * lobe(s1, math.cos(2 * t)) for t in ts]
    cos_h = [math.cos(t) for t in ts]

    def error(s2, log_k2):
        k2 = math.exp(log_k2)
        return sum(math.log((a + k2 * lobe(s2, c)) / b if a + k2 * lobe(s2, c) > 0 else 1e-300) ** 2
                   for a, b, c in zip(p1, g, cos_h))

    def best_k2(s2):
        lo, hi = -16.0, 8.0
        for _ in range(36):
            a, b = lo + (hi - lo) * 0.382, lo + (hi - lo) * 0.618
            if error(s2, a) < error(s2, b):
                hi = b
            else:
                lo = a
        x = (lo + hi) / 2
        return error(s2, x), x

    best = None
    s2 = 0.25
    while s2 < 4096:
        e, x = best_k2(s2)
        if best is None or e < best[0]:
            best = (e, s2, x)
        s2 *= 1.25
    # Refine ln s2 around the grid's best point.
    lo, hi = math.log(best[1] / 1.25), math.log(best[1] * 1.25)
    for _ in range(24):
        a, b = lo + (hi - lo) * 0.382, lo + (hi - lo) * 0.618
        if best_k2(math.exp(a))[0] < best_k2(math.exp(b))[0]:
            hi = b
        else:
            lo = a
    s2 = math.exp((lo + hi) / 2)
    e, x = best_k2(s2)
    k2 = math.exp(x)
    # A second lobe that does not lower the error by 1% is left out (the rough end, where the
    # first lobe already overshoots GGX and a sum of lobes cannot take light away).
    if e > 0.99 * error(s2, -700.0):
        return 0.0, 1.0
    return k2, s2


def write_shader(path, table):
    k2s = ", ".join(f"{k:.6g}" for _, k, _ in table)
    s2s = ", ".join(f"{s:.6g}" for _, _, s in table)
    text = f"""// GENERATED by scripts/fit-specular-tail.py --write-shader: do not edit by hand.
// The tail lobe of `--specular-lobes 2` (docs/materials.md, "Smooth metals: the tail lobe"):
// k2 max(N.H, 0)^s2 in units of F0 E / pi, added to the first lobe k1 max(R.V, 0)^s1, fitted
// to GGX's tail (three.js's BRDF_GGX) along the normal view, at roughness 0, 0.05, ..., 1.
const int kTailNodes = {len(table)};
const float kTailWeight[{len(table)}] = float[{len(table)}]({k2s});
const float kTailShininess[{len(table)}] = float[{len(table)}]({s2s});

// (k2, s2) at `roughness`, linear between the nodes.
vec2 specularTail(float roughness) {{
    float x = clamp(roughness, 0.0, 1.0) * float(kTailNodes - 1);
    int i = min(int(x), kTailNodes - 2);
    float f = x - float(i);
    return vec2(mix(kTailWeight[i], kTailWeight[i + 1], f),
                mix(kTailShininess[i], kTailShininess[i + 1], f));
}}
"""
    with open(path, "w") as f:
        f.write(text)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--write-shader", metavar="PATH")
    parser.add_argument("--plot-data", metavar="DIR")
    args = parser.parse_args()
    table = []
    print("| roughness | s1 | k1 | tail k2 | tail s2 | 2 lobes: rms ln(lobes / GGX) | max | 1 lobe below GGX / 10 from |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in ROUGHNESS_NODES:
        k2, s2 = fit(r)
        table.append((r, k2, s2))
        s1, k1 = first_lobe(r)
        rms, worst, dark_from = log_errors(r, k2, s2)
        dark = "-" if dark_from is None else f"{dark_from:.1f} deg"
        print(f"| {r:.2f} | {s1:.2f} | {k1:.2f} | {k2:.4g} | {s2:.3g} | {rms:.2f} | {worst:.2f} | {dark} |",
              flush=True)
    if args.write_shader:
        write_shader(args.write_shader, table)
    if args.plot_data:
        os.makedirs(args.plot_data, exist_ok=True)
        for r, k2, s2 in table:
            if r not in (0.15, 0.25, 0.5):
                continue
            with open(os.path.join(args.plot_data, f"tail-{r:.2f}.dat"), "w") as f:
                f.write("# theta_h_degrees ggx one_lobe two_lobes\n")
                for t, g, p1, p2 in curves(r, k2, s2):
                    f.write(f"{math.degrees(t):.4f} {g:.6e} {max(p1, 1e-30):.6e} {max(p2, 1e-30):.6e}\n")


if __name__ == "__main__":
    main()
