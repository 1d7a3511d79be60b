# The standard benchmark scene in Yade (run by run_peers.sh): pendular's settled bed read from its
# LAMMPS data file, dt = 1e-6 s, gravity, the box's floor and four side walls, and the same contact law
# as far as Yade's viscoelastic materials allow:
#  - Yade puts two materials' stiffnesses (and dampings) in series, so each material carries twice the
#    pair's value: kn = 2e3 N/m gives a pair k_n = 1e3 N/m.
#  - normal damping cn: the pair value that gives e_n = 0.3 for two 2 mm grains, doubled likewise;
#    tangential: no spring (ks = 0) and a viscous force cs = cn capped by Coulomb (mu = 0.4), as
#    pendular's regularized friction.
#  - wet: ViscElCapMat with the Soulie law and one bridge volume for every bond (pendular's mean at
#    w = 0.01). Yade forms a bridge when two grains first touch and applies no capillary force while
#    they overlap, so in a settled bed its wet number is the dry work plus the bridges' bookkeeping.
# Arguments: bed.data steps skin_m wet(0|1) bridge_volume_m3. Prints one line "yade <mode> ...".
import math
import sys
import time

from yade import *

bed, steps, skin, wet, bridge_volume = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4] == "1", float(sys.argv[5])

grains, box = [], [0.0, 0.0]
with open(bed) as f:
    lines = f.read().splitlines()
for line in lines:
    parts = line.split()
    if len(parts) == 4 and parts[2] == "xlo":
        box[0] = float(parts[1])
    if len(parts) == 4 and parts[2] == "ylo":
        box[1] = float(parts[1])
start = next(k for k, line in enumerate(lines) if line.startswith("Atoms")) + 2
for line in lines[start:]:
    parts = line.split()
    if len(parts) < 7:
        break
    grains.append((float(parts[2]) / 2, float(parts[3]), float(parts[4]), float(parts[5]), float(parts[6])))

k_pair, e_n, mu = 1e3, 0.3, 0.4
m_eff = 2500 * math.pi / 6 * 2e-3 ** 3 / 2
zeta = -math.log(e_n) / math.sqrt(math.pi ** 2 + math.log(e_n) ** 2)
c_pair = 2 * zeta * math.sqrt(m_eff * k_pair)
common = dict(kn=2 * k_pair, cn=2 * c_pair, ks=0.0, cs=2 * c_pair, frictionAngle=math.atan(mu), density=2500)
if wet:
    material = ViscElCapMat(Capillar=True, Vb=bridge_volume, gamma=0.073, theta=0.0, CapillarType="Soulie", **common)
    physics, law = Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys(), Law2_ScGeom_ViscElCapPhys_Basic()
else:
    material = ViscElMat(**common)
    physics, law = Ip2_ViscElMat_ViscElMat_ViscElPhys(), Law2_ScGeom_ViscElPhys_Basic()
mat = O.materials.append(material)
for r, _, x, y, z in grains:
    O.bodies.append(sphere((x, y, z), r, material=mat))
for position, axis in ((0.0, 2), (0.0, 0), (box[0], 0), (0.0, 1), (box[1], 1)):
    O.bodies.append(wall(position, axis=axis, material=mat))
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=skin),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [physics], [law]),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -9.81)),
]
O.dt = 1e-6
O.run(100, True)  # as LAMMPS's warm-up run
t0 = time.time()
O.run(steps, True)
seconds = time.time() - t0
contacts = sum(1 for i in O.interactions if i.isReal)
print("yade {} threads={} grains={} steps={} seconds={:.3f} particle_steps_per_s={:.4g} interactions={}".format(
    "wet" if wet else "dry", O.numThreads, len(grains), steps, seconds, len(grains) * steps / seconds, contacts))
