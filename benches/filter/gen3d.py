# writes cube/octa/trunc .ext and .pts: the cube [-1,1]^3, the octahedron conv(±e_k) and the
# truncated octahedron (the permutations of (0, ±1, ±2)), each with N (default 100 000)
# uniform strictly interior points with coordinates p/64 (seed 13, exact rejection)
import itertools, random, sys
random.seed(13)
N = int(sys.argv[1]) if len(sys.argv) > 1 else 100000
def write_ext(name, vs):
    with open(name, "w") as f:
        f.write("V-representation\nbegin\n%d 4 integer\n" % len(vs))
        for v in vs: f.write("1 " + " ".join(str(c) for c in v) + "\n")
        f.write("end\n")
cube = [v for v in itertools.product((-1, 1), repeat=3)]
octa = [tuple(s if i == k else 0 for i in range(3)) for k in range(3) for s in (1, -1)]
trunc = sorted({tuple(p) for b in itertools.product((1, -1), (2, -2)) for p in itertools.permutations((0,) + b)})
inside = {  # strict interior, in units of 1/64
    "cube": (cube, 64, lambda x: max(map(abs, x)) < 64),
    "octa": (octa, 64, lambda x: sum(map(abs, x)) < 64),
    "trunc": (trunc, 128, lambda x: max(map(abs, x)) < 128 and sum(map(abs, x)) < 192),
}
for name, (vs, r, ok) in inside.items():
    write_ext(name + ".ext", vs)
    out = []
    while len(out) < N:
        x = [random.randint(-r, r) for _ in range(3)]
        if ok(x): out.append(x)
    with open(name + ".pts", "w") as f:
        for x in out: f.write(" ".join("%d/64" % c for c in x) + "\n")
