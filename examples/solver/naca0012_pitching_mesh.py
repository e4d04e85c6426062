#!/usr/bin/env python3
"""O-grid of the NACA 0012 for checks of the pitching validation case (naca0012_pitching_m020.toml).

The SU2 regression mesh (data/meshes/naca0012) has its far field 20 chords out; at k = 0.1 the
shed wake's wavelength is pi c / k = 31 chords. This grid puts the far field R chords from
mid-chord with a geometric radial spacing, at about the same node count (docs/validation.md:
128 48 100 0.008 gave the same lift phase as the SU2 mesh, -6.59 against -6.57 deg).

Points: theta_i = 2 pi i / N around (x = (1 + cos theta) / 2: cosine clustering at the leading
and trailing edges, closed trailing edge), straight lines from the surface point to the circle
point at the same theta, layer j at s_j = d1 (g^j - 1) / (g - 1) / R of the line. Quadrilaterals,
counter-clockwise; markers airfoil and farfield.
Usage: naca0012_pitching_mesh.py N LAYERS R_CHORDS FIRST_SPACING OUT.su2
"""
import math
import sys


def thickness(x):
    # NACA 0012 with the closed trailing edge (last coefficient -0.1036).
    return 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)


def growth(layers, ratio):
    lo, hi = 1.0 + 1e-9, 2.0
    for _ in range(200):
        g = 0.5 * (lo + hi)
        if (g**layers - 1.0) / (g - 1.0) < ratio:
            lo = g
        else:
            hi = g
    return 0.5 * (lo + hi)


def main():
    n, layers, radius, d1, out = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), float(
        sys.argv[4]), sys.argv[5]
    g = growth(layers, radius / d1)
    s = [d1 * (g**j - 1.0) / (g - 1.0) / radius for j in range(layers + 1)]
    s[-1] = 1.0
    points = []
    for j in range(layers + 1):
        for i in range(n):
            th = 2.0 * math.pi * i / n
            x = 0.5 * (1.0 + math.cos(th))
            y = math.copysign(thickness(max(x, 0.0)), math.sin(th)) if 0 < i < n else 0.0
            if i == 0 or 2 * i == n:
                y = 0.0
            qx, qy = 0.5 + radius * math.cos(th), radius * math.sin(th)
            points.append((x + s[j] * (qx - x), y + s[j] * (qy - y)))
    idx = lambda i, j: j * n + (i % n)
    cells = [(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1))
             for j in range(layers) for i in range(n)]
    # theta increases counter-clockwise and j outward: (i,j),(i+1,j),(i+1,j+1) turns clockwise,
    # so write the quadrilaterals reversed.
    with open(out, "w") as f:
        f.write(f"% NACA 0012 O-grid: {n} x {layers} quadrilaterals, far field {radius:g} chords,"
                f" first spacing {d1:g} c, growth {g:.5f} (examples/solver/naca0012_pitching_mesh.py)\n")
        f.write("NDIME= 2\n")
        f.write(f"NELEM= {len(cells)}\n")
        for k, c in enumerate(cells):
            f.write(f"9\t{c[3]}\t{c[2]}\t{c[1]}\t{c[0]}\t{k}\n")
        f.write(f"NPOIN= {len(points)}\n")
        for k, (x, y) in enumerate(points):
            f.write(f"{x:.15g}\t{y:.15g}\t{k}\n")
        f.write("NMARK= 2\n")
        for name, j in (("airfoil", 0), ("farfield", layers)):
            f.write(f"MARKER_TAG= {name}\nMARKER_ELEMS= {n}\n")
            for i in range(n):
                f.write(f"3\t{idx(i, j)}\t{idx(i + 1, j)}\n")


if __name__ == "__main__":
    main()
