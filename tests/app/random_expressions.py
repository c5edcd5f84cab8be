#!/usr/bin/env python3
"""Random scene expressions with the values Python computes for them, for the property test
of the expression parser (tests/app/expression_test.cpp).

Each expression is a random tree whose units agree (a length plus a length, an angle in a
sine, a whole power of a quantity), over numbers, quantities with units and parameters, in a
scene whose units are inches and pounds-force (psi). Python evaluates the same tree as it
builds it, holding each value in the scene's coherent units (in, lbf, rad), as the parser
does. Every tenth line is a tree made inconsistent on purpose (a length plus an angle), which
the parser must refuse.

Output, one line per case, tab-separated:
  P  name  value  dims            a parameter the expressions may use
  E  text  value  dims            an expression and its value
  X  text  left   right           an expression the parser must refuse, and the two terms it adds
dims are the exponents of length, force, angle as "l,f,a".
"""
import math
import random
import sys

INCH = 0.0254
LBF = 4.4482216152605
EPS = sys.float_info.epsilon


def coherent_si(l, f):
    # The order of the parser's coherentSi: length powers first, then force powers.
    s = 1.0
    for _ in range(abs(l)):
        s = s * INCH if l > 0 else s / INCH
    for _ in range(abs(f)):
        s = s * LBF if f > 0 else s / LBF
    return s


def snapped(r):
    return 1.0 if abs(r - 1.0) <= 8 * EPS else r


UNITS = {  # name: (SI size, dims)
    "m": (1.0, (1, 0, 0)), "cm": (1e-2, (1, 0, 0)), "mm": (1e-3, (1, 0, 0)), "in": (INCH, (1, 0, 0)), "ft": (0.3048, (1, 0, 0)),
    "N": (1.0, (0, 1, 0)), "mN": (1e-3, (0, 1, 0)), "lbf": (LBF, (0, 1, 0)),
    "Pa": (1.0, (-2, 1, 0)), "kPa": (1e3, (-2, 1, 0)), "MPa": (1e6, (-2, 1, 0)), "psi": (LBF / (INCH * INCH), (-2, 1, 0)),
    "rad": (1.0, (0, 0, 1)), "deg": (math.pi / 180.0, (0, 0, 1)),
    "N*m": (1.0, (1, 1, 0)), "lbf*in": (LBF * INCH, (1, 1, 0)),
}
NONE = (0, 0, 0)
ANGLE = (0, 0, 1)


def unit_value(name):
    si, d = UNITS[name]
    return snapped(si / coherent_si(d[0], d[1])), d


def number_text(rng):
    mant = rng.choice(["{:.3f}", "{:.1f}", "{:.0f}", "{:.2e}"]).format(rng.uniform(0.1, 9.9))
    return mant, float(mant)


class Gen:
    def __init__(self, rng, params):
        self.rng = rng
        self.params = params  # name -> (value, dims)

    def leaf(self, want=None):
        r = self.rng.random()
        if want is None:
            want = self.rng.choice([NONE, (1, 0, 0), (0, 1, 0), ANGLE, (-2, 1, 0)])
        if want != NONE and not any(d == want for si, d in UNITS.values()):
            return self.compound(want)
        names = [n for n, (v, d) in self.params.items() if d == want]
        if names and r < 0.35:
            n = self.rng.choice(names)
            return n, self.params[n][0], want
        text, v = number_text(self.rng)
        if want == NONE:
            return text, v, NONE
        units = [u for u, (si, d) in UNITS.items() if d == want]
        u = self.rng.choice(units)
        factor, d = unit_value(u)
        sep = self.rng.choice([" ", ""]) if u[0].isalpha() else " "
        return text + sep + u, v * factor, d

    def compound(self, want):
        """A product of whole powers of a length, a force and an angle with dimensions `want`."""
        text, v = number_text(self.rng)
        for k, base in zip(want, [(1, 0, 0), (0, 1, 0), ANGLE]):
            if k == 0:
                continue
            t, bv, _ = self.leaf(base)
            if bv == 0:
                bv, t = 1.0, "1 " + {(1, 0, 0): "in", (0, 1, 0): "lbf", ANGLE: "rad"}[base]
            text, v = "({} * ({})^({}))".format(text, t, k), v * math.pow(bv, float(k))
        return text, v, want

    def tree(self, depth, want=None):
        """(text, value, dims); the text is parenthesised so Python's order is the parser's."""
        t = self.any_tree(depth, want)
        return t if want is None or t[2] == want else self.leaf(want)

    def any_tree(self, depth, want):
        if depth == 0 or self.rng.random() < 0.25:
            return self.leaf(want)
        kind = self.rng.choice(["add", "sub", "mul", "div", "neg", "pow", "trig", "sqrt", "abs", "minmax", "atan2", "asin"])
        if kind in ("add", "sub"):
            a = self.tree(depth - 1, want)
            b = self.tree(depth - 1, a[2])
            v = a[1] + b[1] if kind == "add" else a[1] - b[1]
            return "({} {} {})".format(a[0], "+" if kind == "add" else "-", b[0]), v, a[2]
        if kind == "mul":
            a = self.tree(depth - 1)
            b = self.tree(depth - 1)
            return "({} * {})".format(a[0], b[0]), a[1] * b[1], tuple(x + y for x, y in zip(a[2], b[2]))
        if kind == "div":
            a = self.tree(depth - 1)
            b = self.tree(depth - 1)
            if abs(b[1]) < 1e-3:
                return a
            return "({} / {})".format(a[0], b[0]), a[1] / b[1], tuple(x - y for x, y in zip(a[2], b[2]))
        if kind == "neg":
            a = self.tree(depth - 1, want)
            return "-{}".format(a[0]), -a[1], a[2]
        if kind == "pow":
            a = self.tree(depth - 1)
            if a[2] == NONE and a[1] > 0:
                e_text, e = number_text(self.rng)
                e = float(e_text)
                if e > 3:
                    return a
                return "({})^{}".format(a[0], e_text), math.pow(a[1], e), NONE
            k = self.rng.choice([-2, -1, 2, 3])
            if a[1] == 0 or abs(a[1]) > 1e6 or abs(a[1]) < 1e-6:
                return a
            return "({})^({})".format(a[0], k), math.pow(a[1], float(k)), tuple(x * k for x in a[2])
        if kind == "trig":
            a = self.tree(depth - 1, self.rng.choice([ANGLE, NONE]))
            f = self.rng.choice(["sin", "cos", "tan"])
            return "{}({})".format(f, a[0]), getattr(math, f)(a[1]), NONE
        if kind == "sqrt":
            a = self.tree(depth - 1, self.rng.choice([NONE, (2, 0, 0), (-2, 2, 0)]))
            if a[1] < 0 or any(x % 2 for x in a[2]):
                return a
            return "sqrt({})".format(a[0]), math.sqrt(a[1]), tuple(x // 2 for x in a[2])
        if kind == "abs":
            a = self.tree(depth - 1, want)
            return "abs({})".format(a[0]), abs(a[1]), a[2]
        if kind == "minmax":
            a = self.tree(depth - 1, want)
            b = self.tree(depth - 1, a[2])
            f = self.rng.choice(["min", "max"])
            return "{}({}, {})".format(f, a[0], b[0]), (min if f == "min" else max)(a[1], b[1]), a[2]
        if kind == "atan2":
            a = self.tree(depth - 1)
            b = self.tree(depth - 1, a[2])
            return "atan2({}, {})".format(a[0], b[0]), math.atan2(a[1], b[1]), ANGLE
        a = self.tree(depth - 1, NONE)
        if abs(a[1]) > 1:
            return a
        f = self.rng.choice(["asin", "acos"])
        return "{}({})".format(f, a[0]), getattr(math, f)(a[1]), ANGLE


def dims_text(d):
    return ",".join(str(x) for x in d)


def main():
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 3000
    rng = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
    params = {}
    g = Gen(rng, params)
    for k in range(12):
        text, v, d = g.leaf(rng.choice([NONE, (1, 0, 0), (0, 1, 0), ANGLE, (-2, 1, 0)]))
        if text in params or not text[0].isdigit():
            continue
        params["p{}".format(k)] = (v, d)
    for name, (v, d) in params.items():
        print("P\t{}\t{!r}\t{}".format(name, v, dims_text(d)))
    made = 0
    while made < count:
        if made % 10 == 9:
            a = g.tree(2, (1, 0, 0))
            b = g.tree(2, ANGLE)
            print("X\t({} + {})\t{}\t{}".format(a[0], b[0], a[0], b[0]))
            made += 1
            continue
        text, v, d = g.tree(rng.randint(1, 6))
        if not math.isfinite(v) or abs(v) > 1e100 or (abs(v) < 1e-100 and v != 0):
            continue
        print("E\t{}\t{!r}\t{}".format(text, v, dims_text(d)))
        made += 1


if __name__ == "__main__":
    main()
