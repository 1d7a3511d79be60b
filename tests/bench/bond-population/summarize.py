#!/usr/bin/python3
"""Issue 36's table: for each reading (experiment) and water content, the bond classes during shear
(steady means, averaged over the confining stresses, +- their spread over the stresses), the bulk
solid fraction during shear, and the Mohr-Coulomb c and mu with their standard errors.
Usage: summarize.py RESULTS [RESULTS ...]  (directories `pendular analyze` has written analysis/ into;
several = several packings, averaged with their standard error over the packings)."""
import csv
import math
import sys
from collections import defaultdict


def mean_and_error(values):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, sd / math.sqrt(n)


def main(directories):
    cases = defaultdict(lambda: defaultdict(list))  # (experiment, w) -> column -> values
    fits = defaultdict(lambda: defaultdict(list))
    for d in directories:
        with open(f"{d}/analysis/cases.csv") as f:
            for row in csv.DictReader(f):
                key = (row["experiment"], float(row["water_content"]))
                for column in ("z_contact_compressive", "z_contact_tensile", "z_gap", "gap_bond_fraction",
                               "sheared_solid_fraction"):
                    cases[key][column].append(float(row[column]))
        with open(f"{d}/analysis/cohesion.csv") as f:
            for row in csv.DictReader(f):
                key = (row["experiment"], float(row["water_content"]))
                fits[key]["c"].append(float(row["c_Pa"]))
                fits[key]["c_error"].append(float(row["c_error_Pa"]))
                fits[key]["mu"].append(float(row["mu"]))
                fits[key]["mu_error"].append(float(row["mu_error"]))
    packings = len(directories)
    print(f"{packings} packing(s); z and phi: mean over stresses and packings (+- standard error); c, mu: "
          + ("mean over packings +- standard error over packings" if packings > 1 else "one packing, +- fit standard error"))
    print()
    print("| reading | w | z c+ | z c- | z- | gap share | phi sheared | c (Pa) | mu |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for key in sorted(cases):
        experiment, w = key
        z = {k: mean_and_error(v) for k, v in cases[key].items()}
        cell = lambda k, f="{:.2f}": (f + " +- " + f).format(*z[k])
        fit = fits.get(key, {})
        if fit and packings > 1:
            c, ce = mean_and_error(fit["c"])
            mu, mue = mean_and_error(fit["mu"])
        elif fit:
            c, ce, mu, mue = fit["c"][0], fit["c_error"][0], fit["mu"][0], fit["mu_error"][0]
        else:
            c = ce = mu = mue = float("nan")
        print(f"| {experiment.replace('bond-population-', '')} | {w:g} | {cell('z_contact_compressive')} | "
              f"{cell('z_contact_tensile')} | {cell('z_gap')} | {cell('gap_bond_fraction')} | "
              f"{cell('sheared_solid_fraction', '{:.3f}')} | {c:.0f} +- {ce:.0f} | {mu:.3f} +- {mue:.3f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
