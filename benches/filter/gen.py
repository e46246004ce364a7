import math, random, sys  # writes pent/poly20/poly100/prism .ext and .pts (100 000 points each, seed 11)
random.seed(11)
def polygon(n, R):
    return [(round(R*math.cos(2*math.pi*k/n)), round(R*math.sin(2*math.pi*k/n))) for k in range(n)]
def inside(poly, x, y):
    n=len(poly)
    for i in range(n):
        (ax,ay),(bx,by)=poly[i],poly[(i+1)%n]
        if (bx-ax)*(y-ay)-(by-ay)*(x-ax) <= 0: return False
    return True
def write_ext(name, vs):
    with open(name,'w') as f:
        f.write("V-representation\nbegin\n%d %d rational\n" % (len(vs), len(vs[0])+1))
        for v in vs: f.write("1 " + " ".join(str(c) for c in v) + "\n")
        f.write("end\n")
def pts(name, poly, N, box):
    (x0,x1,y0,y1)=box
    out=[]
    while len(out)<N:
        x=random.uniform(x0,x1); y=random.uniform(y0,y1)
        if inside(poly,x,y): out.append((x,y))
    with open(name,'w') as f:
        for x,y in out: f.write(repr(x)+" "+repr(y)+"\n")
N=100000
pent=[(0,0),(1,0),(5/4,3/4),(1/2,3/2),(-1/4,3/4)]
with open("pent.ext","w") as f:
    f.write("V-representation\nbegin\n5 3 rational\n1 0 0\n1 1 0\n1 5/4 3/4\n1 1/2 3/2\n1 -1/4 3/4\nend\n")
pts("pent.pts", pent, N, (-0.25,1.25,0,1.5))
for n in (20,100):
    P=polygon(n, 10**6)
    write_ext("poly%d.ext"%n, P)
    pts("poly%d.pts"%n, P, N, (-1e6,1e6,-1e6,1e6))
# 3D: pentagonal prism scaled
pent3=[(0,0),(2,0),(3,2),(1,3),(-1,2)]
vs=[(x,y,z) for z in (0,1) for x,y in pent3]
write_ext("prism.ext", vs)
with open("prism.pts","w") as f:
    c=0
    P=[(2*x,2*y) for x,y in pent3]
    while c<N:
        x=random.uniform(-1,3); y=random.uniform(0,3); z=random.uniform(0,1)
        if inside(pent3,x,y) and 0<z<1:
            f.write("%r %r %r\n"%(x,y,z)); c+=1
