# Fig. 14: polar diagrams of bond directions "at the end of shearing for w = 0.02", in the vertical
# plane along the shear and in the shear plane, for all, strong, weak and tensile bonds.
experiment: fabric
kind: analysis
paper: "Fig. 14"
description: bond-direction fabric at the end of a w = 0.02 yield-loci run
material: ../materials/cards/simulation-mix.yaml
analysis:
  of: yield-loci
  case: {water_content: 0.02, confining_stress: 400 Pa}
checks: [fig14.strong_axis, fig14.tensile_perpendicular, fig14.weak_isotropic, fig14.shear_plane_isotropic]
profiles: {paper: {}, quick: {}, test: {}}
