#!/usr/bin/env python3
"""Fit the classic Phong lobe to three.js r187's GGX with multiple-scattering compensation.

For each roughness r, the glTF/three.js specular radiance per unit of light irradiance is
    g = D_GGX(N.H) V_SmithCorrelated(N.L, N.V) N.L / E_ss(N.V)
(white metal: F = 1; 1 / E_ss is three.js's direct-light compensation 1 + F0 (1 / E_ss - 1)),
and Penumbra's classic term is p = k / pi max(R.V, 0)^s (no N.L, l_s = E / pi). Over view and
light directions spread uniformly over the hemisphere, the script prints, per roughness, the
mapping's (s, k) with its relative L2 error sum (g - k p)^2 / sum g^2 and the (s, k) that
minimise that error (k in closed form for each s on a grid). docs/materials.md, "The rough end",
quotes its output. Needs numpy (Debian: python3-numpy).

    scripts/fit-rough-lobe.py [--samples N]
    scripts/fit-rough-lobe.py --energy    # E_ss at normal view, roughness 0, 0.1, ..., 1

--energy prints the single-scattering energy table PhongMapping's singleScatteringEnergy()
holds (importance-sampled GGX, 2 million samples per roughness; values above 1 are noise and
are written as 1).
"""
import argparse

import numpy as np


def hemisphere(rng, n):
    z = rng.random(n)
    r = np.sqrt(1 - z * z)
    phi = 2 * np.pi * rng.random(n)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], 1)  # uniform: pdf 1 / (2 pi)


def ggx(alpha, n_l, n_v, n_h):
    a2 = alpha * alpha
    d = a2 / (np.pi * (n_h * n_h * (a2 - 1) + 1) ** 2)
    gv = n_l * np.sqrt(a2 + (1 - a2) * n_v * n_v)
    gl = n_v * np.sqrt(a2 + (1 - a2) * n_l * n_l)
    return d * 0.5 / (gv + gl + 1e-9)


def ggx_radiance(alpha, lights, views):
    h = lights + views
    h /= np.linalg.norm(h, axis=1)[:, None]
    n_l, n_v, n_h = (np.clip(x[:, 2], 0, 1) for x in (lights, views, h))
    return ggx(alpha, n_l, n_v, n_h) * n_l


def single_scatter_energy(alpha, n_v, probes):
    """E_ss(N.V): the white-furnace albedo of the single-scattering lobe."""
    view = np.array([[np.sqrt(1 - n_v * n_v), 0.0, n_v]])
    return np.mean(ggx_radiance(alpha, probes, np.repeat(view, len(probes), 0))) * 2 * np.pi


def phong(s, lights, views):
    mirrored = lights * np.array([-1, -1, 1])  # reflect(-L, N) with N = +z
    return np.clip(np.sum(mirrored * views, 1), 0, 1) ** s / np.pi


def mapping(r):
    """scenegraph/PhongMapping.cpp: shininessFromRoughness and specularLobeScale."""
    alpha2 = (r * r) ** 2
    s = float(np.clip((2 / alpha2 - 2) / 4, 0, 8192))
    return s, (s + 0.5 if s < 1 else (s + 2) / 2)


def normal_view_energy(rng, roughness, n=2000000):
    """E_ss(N.V = 1) by sampling half vectors from GGX's D (N.H weighted): f N.L / pdf = 4 Vis V.H N.L / N.H."""
    alpha = max(roughness, 0.045) ** 2
    a2 = alpha * alpha
    u1, u2 = rng.random(n), rng.random(n)
    cos_t = np.sqrt((1 - u1) / (1 + (a2 - 1) * u1))
    sin_t = np.sqrt(1 - cos_t**2)
    phi = 2 * np.pi * u2
    h = np.stack([sin_t * np.cos(phi), sin_t * np.sin(phi), cos_t], 1)
    v_h = h[:, 2]  # V = N = +z
    n_l = np.clip(2 * v_h * h[:, 2] - 1, 0, 1)
    vis = 0.5 / (n_l * 1.0 + np.sqrt(a2 + (1 - a2) * n_l * n_l) + 1e-12)
    return float(np.mean(np.where(n_l > 0, vis * 4 * v_h * n_l / h[:, 2], 0)))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=60000)
    parser.add_argument("--energy", action="store_true")
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    if args.energy:
        print(", ".join(f"{min(1.0, normal_view_energy(rng, i / 10)):.4f}" for i in range(11)))
        return
    probes = hemisphere(rng, 200000)
    views, lights = hemisphere(rng, args.samples), hemisphere(rng, args.samples)
    grid = np.concatenate([np.linspace(0, 3, 31), np.geomspace(3, 200, 60)])
    print("| roughness | mapping s | mapping k | error | fitted s | fitted k | error |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for r in (0.3, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0):
        alpha = max(r, 0.045) ** 2
        n_vs = np.linspace(0.02, 1, 25)
        energy = np.array([single_scatter_energy(alpha, n, probes) for n in n_vs])
        g = ggx_radiance(alpha, lights, views) / np.interp(views[:, 2], n_vs, energy)

        def error(s, k):
            return np.sum((g - k * phong(s, lights, views)) ** 2) / np.sum(g * g)

        best = None
        for s in grid:
            p = phong(s, lights, views)
            k = np.sum(g * p) / np.sum(p * p)
            e = error(s, k)
            if best is None or e < best[0]:
                best = (e, s, k)
        s, k = mapping(r)
        print(f"| {r:.1f} | {s:.2f} | {k:.2f} | {error(s, k):.3f} | {best[1]:.2f} | {best[2]:.2f} | {best[0]:.3f} |")


if __name__ == "__main__":
    main()
