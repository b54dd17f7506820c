#!/usr/bin/env python3
"""Generates the bundled character "pip" (characters/pip): a friendly round cartoon face drawn as SVG.

Every file is the same parametric drawing: `face(levels)` draws the whole face for a set of muscle levels, and a
state file is that drawing for one muscle at level k/n, cropped (through the SVG viewBox) to its region's
placement. The skin around each feature is therefore identical to the neutral face and the feathered elements
blend in seamlessly. Python standard library only; the generated files are committed, so building needs no Python.

    python3 characters/tools/make_pip.py            # rewrites characters/pip/
"""
import json
import math
import os

W, H = 400, 480
STATES = 3
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pip")

SKIN, SKIN_SHADE, INK, LINE = "#f7d3b5", "#efbc9a", "#6b4330", "#b57b5c"
HAIR, HAIR_DARK, BACKGROUND = "#7b4a2c", "#5e371f", "#e3eff8"
MOUTH, TEETH, TONGUE = "#6a2631", "#fbf7f2", "#d9727a"

# Regions in compositing order (later on top): centre, radii of the elliptic mask, muscles.
REGIONS = [
    ("forehead-left", (116, 134), (54, 48), ["frontalis-left"]),
    ("forehead-right", (284, 134), (54, 48), ["frontalis-right"]),
    # On top of both foreheads: it owns the inner ends of the brows, which the foreheads leave at neutral.
    ("brow-centre", (200, 150), (64, 42), ["frontalis-centre", "corrugator-supercilii"]),
    ("eye-left", (140, 220), (60, 44), ["orbicularis-oculi-left", "eyelid-left"]),
    ("eye-right", (260, 220), (60, 44), ["orbicularis-oculi-right", "eyelid-right"]),
    ("nose", (200, 288), (42, 40), ["levator-labii-superioris"]),
    ("mouth-left", (146, 368), (66, 50), ["zygomaticus-major-left", "buccinator-left", "depressor-anguli-oris-left",
                                          "lips-apart-left"]),
    ("mouth-right", (254, 368), (66, 50), ["zygomaticus-major-right", "buccinator-right", "depressor-anguli-oris-right",
                                           "lips-apart-right"]),
    ("chin", (200, 420), (56, 28), ["mentalis", "jaw-drop"]),
]


def f(v):
    return ("%.2f" % v).rstrip("0").rstrip(".")


def smoothstep(a, b, x):
    t = min(1.0, max(0.0, (x - a) / (b - a)))
    return t * t * (3 - 2 * t)


def path(points):
    """A smooth path through points (Catmull-Rom as cubic Béziers)."""
    d = "M%s %s" % (f(points[0][0]), f(points[0][1]))
    for i in range(len(points) - 1):
        p0 = points[max(i - 1, 0)]
        p1, p2 = points[i], points[i + 1]
        p3 = points[min(i + 2, len(points) - 1)]
        c1 = (p1[0] + (p2[0] - p0[0]) / 6, p1[1] + (p2[1] - p0[1]) / 6)
        c2 = (p2[0] - (p3[0] - p1[0]) / 6, p2[1] - (p3[1] - p1[1]) / 6)
        d += " C%s %s %s %s %s %s" % (f(c1[0]), f(c1[1]), f(c2[0]), f(c2[1]), f(p2[0]), f(p2[1]))
    return d


def stroke(d, colour=LINE, width=2.6, extra=""):
    return '<path d="%s" fill="none" stroke="%s" stroke-width="%s" stroke-linecap="round" stroke-linejoin="round"%s/>' % (
        d, colour, f(width), extra)


def mirror(points, side):
    return [(W - x, y) for x, y in points] if side == "right" else points


def brow(side, lv):
    """An eyebrow from its outer end (t=0) to its inner end (t=1). The outer part belongs to the forehead region
    (frontalis left/right), the inner part to brow-centre (frontalis-centre, corrugator), so each muscle moves only
    the part of the brow inside its own region."""
    raise_outer = lv["frontalis-" + side]
    raise_inner = lv["frontalis-centre"]
    knit = lv["corrugator-supercilii"]
    pts = []
    for i in range(15):
        t = i / 14
        x = 100 + 72 * t
        y = 166 - 16 * math.sin(math.pi * (0.15 + 0.8 * t)) + 4 * t
        # The brow's middle (t 0.5..0.64) never moves: it lies where the two regions' masks overlap, so any
        # combination of forehead and brow-centre states composites without a ghosted double brow.
        w_out = 1 - smoothstep(0.0, 0.5, t)
        w_in = smoothstep(0.64, 1.0, t)
        y -= 18 * raise_outer * w_out
        y -= 10 * raise_inner * w_in
        y += 11 * knit * w_in
        x += 7 * knit * w_in
        pts.append((x, y))
    pts = mirror(pts, side)
    return stroke(path(pts), INK, 9 + 1.5 * knit)


def forehead_lines(side, level):
    """Arcs above the outer brow that deepen and lengthen as the frontalis contracts."""
    if level <= 0:
        return ""
    out = []
    for row in range(3):
        if level < row / 3.0 + 0.01:
            continue
        y0 = 134 - 12 * level - 11 * row
        half = (16 + 14 * level) * (1 - 0.18 * row)
        cx = 122 - 3 * row
        pts = [(cx - half + k * half / 4, y0 + 3.5 * ((k - 4) / 4) ** 2 - 3.5) for k in range(9)]
        out.append(stroke(path(mirror(pts, side)), LINE, 1.6 + 1.4 * level))
    return "".join(out)


def centre_lines(lv):
    out = []
    raise_inner, knit = lv["frontalis-centre"], lv["corrugator-supercilii"]
    for row in range(3):
        if raise_inner < row / 3.0 + 0.01:
            continue
        y0 = 132 - 10 * raise_inner - 11 * row
        half = 12 + 12 * raise_inner - 3 * row
        pts = [(200 - half + k * half / 3, y0 - 2.5 * math.sin(math.pi * k / 6)) for k in range(7)]
        out.append(stroke(path(pts), LINE, 1.4 + 1.4 * raise_inner))
    if knit > 0:
        for dx in (-7, 7):
            top, bottom = 172 - 22 * knit, 174
            pts = [(200 + dx, bottom), (200 + dx * (1 + 0.25 * knit), (top + bottom) / 2), (200 + dx * 0.9, top)]
            out.append(stroke(path(pts), LINE, 1.6 + 1.6 * knit))
    return "".join(out)


def eye(side, lv):
    """A round cartoon eye. QtSvg (before 6.7) ignores clipPath, so the lids are computed as polygons: the part
    of the eye's ellipse above the upper lid curve and below the lower one, filled with skin."""
    squint = lv["orbicularis-oculi-" + side]
    lid = lv["eyelid-" + side]
    cx, cy, rx, ry = 140, 220, 27, 29
    if side == "right":
        cx = W - cx
    out_dir = -1 if side == "left" else 1  # towards the outer corner
    upper = cy - ry + (2 * ry) * (0.9 * lid + 0.25 * squint * (1 - lid))  # upper lid edge at the centre
    lower = cy + ry - (2 * ry) * 0.4 * squint  # lower lid edge rises as the orbicularis squeezes
    closed = lid >= 0.999
    xs = [cx - rx + 2 * rx * k / 40 for k in range(41)]

    def half_height(x):
        return ry * math.sqrt(max(0.0, 1 - ((x - cx) / rx) ** 2))

    def upper_lid(x):  # the lid edge sags in the middle like a real lid
        return upper + 5 * (1 - lid) * (1 - ((x - cx) / rx) ** 2) * (1 if lid > 0 or squint > 0 else 0)

    xo = [cx - rx - 2.5 + 2 * (rx + 2.5) * k / 40 for k in range(41)]  # across the outline's outer edge

    def outer_half_height(x):
        return (ry + 2.5) * math.sqrt(max(0.0, 1 - ((x - cx) / (rx + 2.5)) ** 2))

    def lower_lid(x):
        return lower - 4 * squint * (1 - ((x - cx) / rx) ** 2)

    parts = []
    if not closed:
        parts.append('<ellipse cx="%s" cy="%s" rx="%s" ry="%s" fill="#ffffff"/>' % (cx, cy, rx, ry))
    gx = cx + 3 * (-out_dir)
    if not closed:
        parts.append('<circle cx="%s" cy="%s" r="15" fill="#4d7fb8"/>' % (f(gx), cy + 3))
        parts.append('<circle cx="%s" cy="%s" r="7.5" fill="#23201e"/>' % (f(gx), cy + 3))
        parts.append('<circle cx="%s" cy="%s" r="4.2" fill="#ffffff"/>' % (f(gx + 5), cy - 4))
    if not closed:
        # The outline goes under the lids, so a narrowed eye shows only the outline between them.
        parts.append('<ellipse cx="%s" cy="%s" rx="%s" ry="%s" fill="none" stroke="%s" stroke-width="3.6"/>' % (cx, cy, rx, ry, INK))
    if (lid > 0 or squint > 0) and not closed:
        top = [(x, cy - outer_half_height(x)) for x in xo]
        edge = [(x, min(max(upper_lid(x), cy - outer_half_height(x)), cy + outer_half_height(x))) for x in xo]
        poly = top + edge[::-1]
        parts.append('<path d="M%s Z" fill="%s"/>' % (" L".join("%s %s" % (f(x), f(y)) for x, y in poly), SKIN))
    if squint > 0 and not closed:
        bottom = [(x, cy + outer_half_height(x)) for x in xo]
        edge = [(x, max(min(lower_lid(x), cy + outer_half_height(x)), cy - outer_half_height(x))) for x in xo]
        poly = bottom + edge[::-1]
        parts.append('<path d="M%s Z" fill="%s"/>' % (" L".join("%s %s" % (f(x), f(y)) for x, y in poly), SKIN))
    if closed:
        # A closed eye: one lash line, curved down, with two lashes at the outer corner.
        y = cy + 4 - 8 * squint
        pts = [(cx - rx + k * 2 * rx / 8, y + 7 * math.sin(math.pi * k / 8)) for k in range(9)]
        parts.append(stroke(path(pts), INK, 4.4))
        ox = cx + out_dir * rx
        parts.append(stroke("M%s %s L%s %s" % (f(ox - out_dir * 1), f(y + 1), f(ox + out_dir * 7), f(y - 5)), INK, 3))
        parts.append(stroke("M%s %s L%s %s" % (f(ox - out_dir * 6), f(y + 4), f(ox + out_dir * 2), f(y + 3)), INK, 3))
    else:
        if lid > 0 or squint > 0:
            edge = [(x, upper_lid(x)) for x in xs if upper_lid(x) > cy - half_height(x) + 0.5 and upper_lid(x) < cy + half_height(x)]
            if len(edge) > 1:
                parts.append(stroke(path(edge), INK, 3.6 + 0.8 * lid))
        if squint > 0:
            edge = [(x, lower_lid(x)) for x in xs if lower_lid(x) < cy + half_height(x) - 0.5 and lower_lid(x) > cy - half_height(x)]
            if len(edge) > 1:
                parts.append(stroke(path(edge), INK, 2.8))
    if squint > 0:
        # Crow's feet at the outer corner and a little cheek crease below the eye.
        # The lines fan out from the corner without meeting (so they read as creases, not an arrow).
        for k, (angle, dy) in enumerate(((-24, -8), (0, 0), (24, 8))):
            if squint < k / 3.0 + 0.01 and k != 1:
                continue
            a = math.radians(angle)
            length = 6 + 9 * squint
            x1, y1 = cx + out_dir * (rx + 6 - abs(dy) * 0.3), cy + 2 + dy
            x2 = x1 + out_dir * length * math.cos(a)
            y2 = y1 + length * math.sin(a)
            parts.append(stroke("M%s %s Q%s %s %s %s" % (f(x1), f(y1), f((x1 + x2) / 2), f((y1 + y2) / 2 + 1.5), f(x2), f(y2)), LINE, 1.6 + 1.2 * squint))
        pts = [(cx - 20 + 5 * k, cy + ry + 12 - 5 * squint - 3 * math.sin(math.pi * k / 8)) for k in range(9)]
        parts.append(stroke(path(pts), LINE, 1.4 + 1.2 * squint))
    return "".join(parts)


def nose(lv):
    s = lv["levator-labii-superioris"]
    lift = 5 * s
    cy = 298 - lift
    parts = []
    rx = 19 + 3 * s
    parts.append('<ellipse cx="200" cy="%s" rx="%s" ry="%s" fill="%s"/>' % (f(cy), f(rx), f(14 - s), SKIN_SHADE))
    bottom = [(200 - rx + k * rx / 4, cy + (14 - s) * math.sin(math.pi * k / 8) * 0.95) for k in range(9)]
    parts.append(stroke(path(bottom), INK, 3.2))
    for dx in (-8, 8):
        parts.append('<ellipse cx="%s" cy="%s" rx="%s" ry="%s" fill="%s"/>' % (f(200 + dx * (1 + 0.25 * s)), f(cy + 6), f(3 + 1.4 * s), f(2.2 + 0.6 * s), INK))
    # The bridge: a short line, and wrinkles across it that deepen with the snarl.
    if s <= 0:
        parts.append(stroke(path([(194, 258), (191, 270), (190, 282)]), LINE, 2.2))
    for row in range(3):
        if s < row / 3.0 + 0.01:
            continue
        y = 262 + 7 * row - 2 * s
        half = 8 + 4 * s - 1.5 * row
        parts.append(stroke(path([(198 - half, y + 2.5), (198, y - 1.5), (198 + half, y + 2.5)]), LINE, 1.4 + 1.2 * s))
    if s > 0:
        for side in (-1, 1):
            x0 = 200 + side * (rx + 2)
            parts.append(stroke(path([(x0, cy - 10), (x0 + side * 4, cy - 18 - 6 * s)]), LINE, 1.4 + 1.2 * s))
    return "".join(parts)


def bezier(pts, n=16):
    """Points of a cubic Bézier (4 control points), n + 1 of them from the first to the last."""
    out = []
    for k in range(n + 1):
        t = k / n
        a, b, c, d = (1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3
        out.append(tuple(a * p0 + b * p1 + c * p2 + d * p3 for p0, p1, p2, p3 in zip(*pts)))
    return out


def polyline(points):
    return "M" + " L".join("%s %s" % (f(x), f(y)) for x, y in points)


def mouth_half(side, lv):
    smile = lv["zygomaticus-major-" + side]
    pinch = lv["buccinator-" + side]
    down = lv["depressor-anguli-oris-" + side]
    # The mouth opens with this side's lips-apart muscle (the mouth region's state) or the jaw (the chin's state,
    # which shows the upper part of the open mouth too), so the regions of an open mouth agree where they meet.
    opening = max(lv["lips-apart-" + side], lv["jaw-drop"])
    corner = (152 - 8 * smile + 15 * pinch - 2 * down + 5 * opening, 360 - 22 * smile + 1 * pinch + 20 * down + 7 * opening)
    centre = (200, 372 - 3 * opening)
    # Cubic from the centre (horizontal tangent, so the two halves always meet smoothly) to the corner.
    c1 = (180 - 4 * smile, 372 + 1.5 * smile - 5 * down - 3 * opening)
    c2 = (corner[0] + 12 + 4 * smile, corner[1] + 6 + 16 * smile - 18 * down - 6 * opening)
    pts = [centre, c1, c2, corner]
    pts = mirror(pts, side)
    if opening > 0:
        # The lower lip drops with the jaw: a second cubic from the corner back to the middle, the inside of the
        # mouth between them (dark, the upper teeth and the tongue showing as it opens).
        drop = 30 * opening
        lower = [(200, 372 + drop), (180 - 4 * smile, 372 + drop + 1.5 * smile - 5 * down),
                 (corner[0] + 12 + 4 * smile, corner[1] + 6 + 10 * drop / 30 + 16 * smile - 18 * down), corner]
        lower = mirror(lower, side)
        up, lo = bezier(pts), bezier(lower)
        parts = ['<path d="%s Z" fill="%s"/>' % (polyline(up + lo[::-1]), MOUTH)]
        teeth = [(x, y + min(7 * opening, 0.35 * (yl - y))) for (x, y), (_, yl) in zip(up, lo)][:12]
        parts.append('<path d="%s Z" fill="%s"/>' % (polyline(up[:12] + teeth[::-1]), TEETH))
        tongue = [(x, yl - min(10 * opening, 0.4 * (yl - y))) for (x, y), (_, yl) in zip(up, lo)][:11]
        parts.append('<path d="%s Z" fill="%s"/>' % (polyline(tongue + lo[:11][::-1]), TONGUE))
        parts.append(stroke("M%s %s C%s %s %s %s %s %s" % tuple(f(v) for p in pts for v in p), INK, 5))
        parts.append(stroke("M%s %s C%s %s %s %s %s %s" % tuple(f(v) for p in lower for v in p), INK, 4.4))
    else:
        parts = [stroke("M%s %s C%s %s %s %s %s %s" % tuple(f(v) for p in pts for v in p), INK, 5)]
    cx, cy = pts[3]
    sgn = -1 if side == "left" else 1
    if smile > 0:
        # Nasolabial fold and a dimple at the corner; the cheek apple rides up.
        fold = [(174, 316), (150 - 6 * smile, 326 - 3 * smile), (corner[0] - 11, corner[1] + 8)]
        parts.append(stroke(path(mirror(fold, side)), LINE, 1.4 + 1.6 * smile))
        parts.append(stroke("M%s %s q%s %s %s %s" % (f(cx + sgn * 2), f(cy - 4), f(sgn * 5), f(3), f(sgn * 3), f(9)), INK, 2.4))
    if pinch > 0:
        # Tight corner: a short vertical crease and a hollow under the cheek.
        parts.append(stroke("M%s %s q%s %s %s %s" % (f(cx + sgn * 4), f(cy - 7), f(sgn * 3), f(7), f(0), f(14)), LINE, 1.6 + 1.4 * pinch))
        hollow = [(124 + 6 * pinch, 322), (118 + 8 * pinch, 340), (124 + 6 * pinch, 356)]
        parts.append(stroke(path(mirror(hollow, side)), LINE, 1.2 + 1.2 * pinch, ' stroke-opacity="0.8"'))
    if down > 0:
        # Marionette line below the drooping corner.
        line = [(corner[0] + 2, corner[1] + 6), (corner[0] - 1, corner[1] + 14 + 6 * down), (corner[0] + 3, corner[1] + 18 + 8 * down)]
        parts.append(stroke(path(mirror(line, side)), LINE, 1.4 + 1.4 * down))
    return "".join(parts)


def blush(side, lv):
    smile = lv["zygomaticus-major-" + side]
    pinch = lv["buccinator-" + side]
    x, y = 118 + 4 * pinch, 328 - 9 * smile
    if side == "right":
        x = W - x
    return '<ellipse cx="%s" cy="%s" rx="%s" ry="%s" fill="#f29c94" fill-opacity="0.55"/>' % (f(x), f(y), f(19 - 5 * pinch + 2 * smile), f(12 - 2 * pinch))


def chin(lv):
    m = lv["mentalis"]
    jaw = lv["jaw-drop"]
    if m <= 0 and jaw > 0:
        # The jaw drops: the chin's crease moves down with it and flattens, a shadow under the dropped lower lip.
        y = 424 + 14 * jaw
        parts = ['<ellipse cx="200" cy="%s" rx="%s" ry="%s" fill="%s" fill-opacity="0.6"/>' % (
            f(372 + 30 * jaw + 11), f(16 + 6 * jaw), f(3 + 2 * jaw), SKIN_SHADE)]
        parts.append(stroke(path([(186 - 4 * jaw, y), (200, y + 4 - 2 * jaw), (214 + 4 * jaw, y)]), LINE, 1.6, ' stroke-opacity="0.55"'))
        return "".join(parts)
    if m <= 0:
        return stroke(path([(188, 424), (200, 428), (212, 424)]), LINE, 1.6, ' stroke-opacity="0.55"')
    parts = []
    # The chin boss pushes up: its crease rises and curves more; dimples appear across it.
    y = 424 - 14 * m
    half = 12 + 12 * m
    parts.append(stroke(path([(200 - half, y - 2 * m), (200, y + 4 + 4 * m), (200 + half, y - 2 * m)]), LINE, 1.6 + 1.6 * m))
    dots = [(-14, 430), (0, 436), (14, 430), (-7, 422), (7, 422), (-20, 421), (20, 421)]
    for k, (dx, dy) in enumerate(dots):
        if k >= 2 + int(round(5 * m)):
            break
        parts.append('<ellipse cx="%s" cy="%s" rx="%s" ry="1.6" fill="%s" fill-opacity="%s"/>' % (f(200 + dx), f(dy - 6 * m), f(2 + 1.2 * m), LINE, f(0.5 + 0.4 * m)))
    return "".join(parts)


# The mouth shapes (issue 25; Rhubarb Lip Sync's Preston Blair set) over one mouth area: an ellipse around both
# mouth regions, tall enough for the lower lip of the widest shape. Each shape is (width, upper lip rise, lower lip
# drop, teeth band, tongue band) of an open mouth, or a drawing of its own (A closed, F puckered, X the neutral).
MOUTH_AREA_CENTRE, MOUTH_AREA_RADII = (200, 368), (120, 50)
MOUTH_SHAPES = {
    "A": None,                      # closed, lips pressed (M, B, P)
    "B": (92, 2, 6, 5, 0),          # teeth together, slightly open (most consonants, EE)
    "C": (96, 5, 18, 6, 5),         # open (EH, AE)
    "D": (104, 7, 30, 7, 9),        # wide open (AA)
    "E": (66, 6, 18, 5, 6),         # slightly rounded (AO, ER)
    "F": None,                      # puckered (UW, OW, W)
    "G": (90, 3, 8, 8, 0),          # upper teeth on the lower lip (F, V)
    "H": (92, 5, 20, 6, 14),        # tongue up behind the teeth (L)
    "X": None,                      # rest: the neutral mouth
}


def open_mouth(width, up, down, teeth, tongue):
    """An open mouth centred under the nose: an upper and a lower lip (cubics between the corners), the dark inside
    between them, the upper teeth along the upper lip and the tongue along the lower."""
    cy = 372
    left, right = (200 - width / 2, cy - 8), (200 + width / 2, cy - 8)
    upper = [left, (left[0] + width * 0.22, cy - 1.3 * up), (right[0] - width * 0.22, cy - 1.3 * up), right]
    lower = [left, (left[0] + width * 0.18, cy + 1.33 * down), (right[0] - width * 0.18, cy + 1.33 * down), right]
    up_pts, lo_pts = bezier(upper), bezier(lower)
    parts = ['<path d="%s Z" fill="%s"/>' % (polyline(up_pts + lo_pts[::-1]), MOUTH)]
    if teeth > 0:
        band = [(x, y + min(teeth, 0.5 * (yl - y))) for (x, y), (_, yl) in zip(up_pts, lo_pts)]
        parts.append('<path d="%s Z" fill="%s"/>' % (polyline(up_pts[2:-2] + band[2:-2][::-1]), TEETH))
    if tongue > 0:
        band = [(x, yl - min(tongue, 0.55 * (yl - y))) for (x, y), (_, yl) in zip(up_pts, lo_pts)]
        parts.append('<path d="%s Z" fill="%s"/>' % (polyline(band[3:-3] + lo_pts[3:-3][::-1]), TONGUE))
    parts.append(stroke("M%s %s C%s %s %s %s %s %s" % tuple(f(v) for p in upper for v in p), INK, 5))
    parts.append(stroke("M%s %s C%s %s %s %s %s %s" % tuple(f(v) for p in lower for v in p), INK, 4.4))
    return "".join(parts)


def mouth_shape(letter):
    if letter == "X":
        neutral = {m: 0.0 for m in ALL_MUSCLES}
        return mouth_half("left", neutral) + mouth_half("right", neutral)
    if letter == "A":
        # Lips pressed together: a straight, slightly narrower line with the lips bulging a little above and below.
        parts = [stroke(path([(158, 366), (180, 370), (200, 370.5), (220, 370), (242, 366)]), INK, 5.4)]
        parts.append(stroke(path([(184, 363), (200, 361), (216, 363)]), LINE, 1.8))
        parts.append(stroke(path([(184, 378), (200, 381), (216, 378)]), LINE, 1.8))
        return "".join(parts)
    if letter == "F":
        # Puckered: a small rounded opening inside a ring of pushed-out lips, creases fanning from it.
        parts = ['<ellipse cx="200" cy="372" rx="20" ry="17" fill="#e59a8f" stroke="%s" stroke-width="4"/>' % INK]
        parts.append('<ellipse cx="200" cy="373" rx="9" ry="8" fill="%s" stroke="%s" stroke-width="2.6"/>' % (MOUTH, INK))
        for dx in (-1, 1):
            parts.append(stroke(path([(200 + dx * 24, 364), (200 + dx * 30, 372), (200 + dx * 24, 380)]), LINE, 1.6))
        return "".join(parts)
    return open_mouth(*MOUTH_SHAPES[letter])


def face(lv, mouth=None):
    eye_l = eye("left", lv)
    eye_r = eye("right", lv)
    body = []
    body.append('<rect width="%d" height="%d" fill="%s"/>' % (W, H, BACKGROUND))
    # Neck and shirt, ears, head.
    body.append('<path d="M150 420 L150 490 L250 490 L250 420 Z" fill="%s" stroke="%s" stroke-width="4"/>' % (SKIN_SHADE, INK))
    body.append('<path d="M60 480 C80 450 140 446 200 452 C260 446 320 450 340 480 Z" fill="#6fae8f" stroke="%s" stroke-width="4"/>' % INK)
    for x in (46, W - 46):
        body.append('<ellipse cx="%d" cy="262" rx="22" ry="34" fill="%s" stroke="%s" stroke-width="4"/>' % (x, SKIN, INK))
        body.append('<path d="M%d 250 q%d 12 0 26" fill="none" stroke="%s" stroke-width="2.4" stroke-linecap="round"/>' % (x + (-6 if x < 200 else 6), 8 if x < 200 else -8, LINE))
    body.append('<ellipse cx="200" cy="258" rx="158" ry="196" fill="%s" stroke="%s" stroke-width="4.5"/>' % (SKIN, INK))
    # Forehead lines run under the hair.
    body.append(forehead_lines("left", lv["frontalis-left"]))
    body.append(forehead_lines("right", lv["frontalis-right"]))
    body.append(centre_lines(lv))
    # Hair: a rounded cap with a side-swept fringe, ending above the forehead.
    body.append('<path d="M44 262 C28 150 90 52 200 50 C312 50 374 150 356 262 C350 216 338 170 318 142 '
                'C300 104 264 92 226 92 C208 100 190 104 170 98 C136 88 104 98 86 124 C66 158 54 214 44 262 Z" '
                'fill="%s" stroke="%s" stroke-width="4.5" stroke-linejoin="round"/>' % (HAIR, INK))
    body.append(stroke("M120 80 C150 68 190 66 222 76", HAIR_DARK, 3))
    body.append(stroke("M250 82 C290 92 320 118 334 150", HAIR_DARK, 3))
    body.append(stroke("M226 92 C220 84 224 76 236 70", HAIR_DARK, 3))
    body.append(brow("left", lv))
    body.append(brow("right", lv))
    body.append(eye_l)
    body.append(eye_r)
    body.append(blush("left", lv))
    body.append(blush("right", lv))
    body.append(nose(lv))
    if mouth:
        body.append(mouth_shape(mouth))
    else:
        body.append(mouth_half("left", lv))
        body.append(mouth_half("right", lv))
    body.append(chin(lv))
    return "".join(body)


def document(lv, box, mouth=None):
    x, y, w, h = box
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<!-- pip, a CoArt Studio bundled character; generated by characters/tools/make_pip.py -->\n'
            '<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="%d %d %d %d">%s</svg>\n'
            % (w, h, x, y, w, h, face(lv, mouth)))


ALL_MUSCLES = [m for _, _, _, ms in REGIONS for m in ms]


def placement(centre, radii):
    (cx, cy), (rx, ry) = centre, radii
    return [cx - rx, cy - ry, 2 * rx, 2 * ry]


def polygon(centre, radii, vertices=32):
    (cx, cy), (rx, ry) = centre, radii
    return [[round(cx + rx * math.cos(2 * math.pi * k / vertices), 1), round(cy + ry * math.sin(2 * math.pi * k / vertices), 1)]
            for k in range(vertices)]


def main():
    neutral = {m: 0.0 for m in ALL_MUSCLES}
    os.makedirs(os.path.join(OUT, "states"), exist_ok=True)
    with open(os.path.join(OUT, "neutral.svg"), "w") as fh:
        fh.write(document(neutral, (0, 0, W, H)))
    regions = []
    for name, centre, radii, muscles in REGIONS:
        box = placement(centre, radii)
        entry = {"name": name, "placement": box, "mask": {"polygon": polygon(centre, radii)}, "muscles": []}
        os.makedirs(os.path.join(OUT, "states", name), exist_ok=True)
        for muscle in muscles:
            files = []
            for k in range(1, STATES + 1):
                lv = dict(neutral)
                lv[muscle] = k / STATES
                rel = "states/%s/%s-%d.svg" % (name, muscle, k)
                with open(os.path.join(OUT, rel), "w") as fh:
                    fh.write(document(lv, box))
                files.append(rel)
            entry["muscles"].append({"muscle": muscle, "states": files})
        regions.append(entry)
    # The mouth shapes, each the whole face with that mouth, cropped to the mouth area.
    area = placement(MOUTH_AREA_CENTRE, MOUTH_AREA_RADII)
    os.makedirs(os.path.join(OUT, "mouth"), exist_ok=True)
    shapes = {}
    for letter in MOUTH_SHAPES:
        rel = "mouth/%s.svg" % letter
        with open(os.path.join(OUT, rel), "w") as fh:
            fh.write(document(neutral, area, letter))
        shapes[letter] = rel
    manifest = {
        "format": "coart-character",
        "version": 1,
        "name": "pip",
        "description": "A friendly round cartoon face; original art for CoArt Studio (generated by characters/tools/make_pip.py).",
        "canvas": [W, H],
        "neutral": "neutral.svg",
        "feather": 10,
        "regions": regions,
        "mouth": {"area": area, "mask": {"polygon": polygon(MOUTH_AREA_CENTRE, MOUTH_AREA_RADII)}, "shapes": shapes},
    }
    with open(os.path.join(OUT, "manifest.json"), "w") as fh:
        json.dump(manifest, fh, indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
