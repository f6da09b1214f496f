#!/usr/bin/env python3
# Draws the figure gmsh_background_field of the manual: the meshes gmsh makes with
# the raw and with the graded size field of examples/Mesh_gradation/gmsh_background_field.cpp, side
# by side, in a window over the layer, as an SVG file. Input: the files that the test
# gmsh_pipeline writes in <build>/test/Mesh_gradation/gmsh_pipeline/.
#
#   python3 doc/draw_gmsh_meshes.py <build>/test/Mesh_gradation/gmsh_pipeline out.svg
#
# The PNG of the manual is a screenshot of that SVG (doc/build_manual.sh's Chromium).
import math
import sys


def read_medit(path):
    """The vertices (x, y) and triangles (0-based) of an ASCII Medit .mesh file."""
    tokens = open(path).read().split()
    points, triangles, i = [], [], 0
    while i < len(tokens):
        t = tokens[i]
        if t == "Dimension":
            dimension = int(tokens[i + 1])
            i += 2
        elif t == "Vertices":
            n = int(tokens[i + 1])
            i += 2
            for _ in range(n):
                points.append((float(tokens[i]), float(tokens[i + 1])))
                i += dimension + 1
        elif t == "Triangles":
            n = int(tokens[i + 1])
            i += 2
            for _ in range(n):
                triangles.append(tuple(int(v) - 1 for v in tokens[i:i + 3]))
                i += 4
        elif t in ("Edges", "Tetrahedra"):
            n, width = int(tokens[i + 1]), 3 if t == "Edges" else 5
            i += 2 + n * width
        else:
            i += 1
    return points, triangles


# The layer of the example: within 0.01 of the circle of radius 0.3 around (0.5, 0.5).
def in_layer(p):
    return abs(math.hypot(p[0] - 0.5, p[1] - 0.5) - 0.3) <= 0.01


window = (0.12, 0.12, 0.42, 0.42)  # x0, y0, x1, y1: an eighth of the circle
panel, margin, top = 520, 30, 60


def panel_svg(points, triangles, left, title):
    x0, y0, x1, y1 = window
    s = panel / (x1 - x0)

    def xy(p):
        return left + (p[0] - x0) * s, top + (y1 - p[1]) * s

    edges = set()
    for t in triangles:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            pa, pb = points[a], points[b]
            if max(pa[0], pb[0]) < x0 or min(pa[0], pb[0]) > x1 or max(pa[1], pb[1]) < y0 or min(pa[1], pb[1]) > y1:
                continue
            edges.add((min(a, b), max(a, b)))
    d = []
    for a, b in sorted(edges):
        (ax, ay), (bx, by) = xy(points[a]), xy(points[b])
        d.append("M%.1f %.1fL%.1f %.1f" % (ax, ay, bx, by))
    out = ['<clipPath id="c%d"><rect x="%d" y="%d" width="%d" height="%d"/></clipPath>' % (left, left, top, panel, panel)]
    # The layer: the ring between radii 0.29 and 0.31, shaded.
    cx, cy = xy((0.5, 0.5))
    out.append('<g clip-path="url(#c%d)">' % left)
    out.append('<circle cx="%.1f" cy="%.1f" r="%.1f" fill="none" stroke="#f4c27a" stroke-width="%.1f"/>'
               % (cx, cy, 0.3 * s, 0.02 * s))
    out.append('<path d="%s" stroke="#1f3b73" stroke-width="0.6" fill="none"/>' % "".join(d))
    out.append('</g>')
    out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#404040"/>' % (left, top, panel, panel))
    n_layer = sum(1 for p in points if in_layer(p))
    out.append('<text x="%d" y="%d" font-size="16" font-family="sans-serif" fill="#202020">%s</text>'
               % (left, top - 28, title))
    out.append('<text x="%d" y="%d" font-size="14" font-family="sans-serif" fill="#404040">'
               '%d vertices, %d in the layer</text>' % (left, top - 10, len(points), n_layer))
    return out


def main():
    directory, output = sys.argv[1], sys.argv[2]
    raw = read_medit(directory + "/remeshed_raw.mesh")
    graded = read_medit(directory + "/remeshed_graded.mesh")
    width, height = 2 * panel + 3 * margin, top + panel + 40
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d">'
           % (width, height, width, height),
           '<rect width="100%" height="100%" fill="white"/>']
    svg += panel_svg(*raw, margin, "gmsh with the raw field as background")
    svg += panel_svg(*graded, 2 * margin + panel, "gmsh with the graded field (gamma0 = 1.5)")
    svg.append('<text x="%d" y="%d" font-size="13" font-family="sans-serif" fill="#404040">'
               'The window [0.12, 0.42] x [0.12, 0.42] of the unit square; shaded: the layer '
               '(size 0.004 within 0.01 of the circle of radius 0.3), elsewhere size 0.05.</text>'
               % (margin, top + panel + 25))
    svg.append('</svg>')
    open(output, "w").write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
