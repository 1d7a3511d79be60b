# Reference values of the paper (docs/experiments.md) with their tolerances. Each names the measurement
# that yields our value (validation/checker.cpp), how to compare, the source in the paper, and why
# the tolerance is what it is. Table II's rows live in the material cards and are read from there
# (compare: card); no reference number is repeated in code. `ci` says whether the CI validation stage
# (`pendular validate --ci` on the test profile's tiny cell) judges the check, and `ci_why` why: the
# stage holds the checks that judge the laws, the attribution, Table II and the methods, which a
# tiny cell supports; a change that breaks one of them breaks CI.
references:
  - id: fig8.kappa
    quantity: kappa = f_0 / sqrt(R1 R2), mean over the Fig. 8 volumes (N/m)
    source: Eq. kappa
    measure: capillary-law.kappa_mean
    compare: relative
    value: 0.4
    tolerance: 0.032
    why: the law itself gives -1.6 % to +3.2 % of 0.4 N/m over V* = 1e-1 .. 1e-4
    ci: true
    ci_why: "the capillary law alone, no cell: the test profile computes it exactly as the paper's scale does"
  - id: fig8.rupture_distance
    quantity: "largest |delta_max - V_b^(1/3)| / V_b^(1/3) over the Fig. 8 volumes (theta = 0)"
    source: Lian et al., as used by the paper
    measure: capillary-law.rupture_error
    compare: below
    value: 1.0e-12
    why: the same formula, so only rounding separates them
    ci: true
    ci_why: "the capillary law alone, no cell"
  - id: fig16.z_rises_then_saturates
    quantity: wet coordination z(w) from the attribution, w = 1e-4 .. 0.05
    source: Fig. 16
    measure: bond-attribution.z_rise_beyond_0.01
    compare: below
    value: 0.125   # 9 / 8 - 1
    why: >-
      "z increases with w and saturates beyond w = w_m" (w_m ~ 0.001), yet the text gives z = 8 at
      w = 0.01 and Table II the saturated z = 9: by the paper's own numbers a saturated z still rises by
      9 / 8 - 1 = 12.5 % beyond w = 0.01, so that is the most the check allows from 0.01 to the sweep's
      end (and z must rise with w at all)
    previous:
      measure: bond-attribution.z_curve
      compare: rises-then-saturates
      value: 0.3333333333333333
      reading: the last decade's rise of z under a third of the first decade's
      changed_because: >-
        a third was our number, not the paper's; the paper's z = 8 at w = 0.01 and z = 9 at saturation
        (Table II) are its only measure of how flat "saturates" is
    ci: false
    ci_why: "needs the sweep's fine steps in w; the test profile attributes four water contents in a 14 mm cell"
  - id: fig16.z_at_0.01
    quantity: z at w = 0.01 after attribution
    source: Sample preparation, Fig. 16 (Table II lists 9)
    measure: bond-attribution.z_at_0.01
    compare: absolute
    value: 8
    tolerance: 1.0
    why: the text gives 8 and Table II 9; a band of 1 covers both and the cell size
    ci: true
    ci_why: "the attribution's coordination at w = 0.01 is the law's and the packing's; the 14 mm cell's walls lower it by less than the band"
  - id: fig9.no_wet_peak
    quantity: wet (w = 0.01) tau peak over tau_m, 300 Pa
    source: Fig. 9 ("no stress peak in the wet case")
    measure: stress-strain.wet_peak_ratio
    previous:
      measure: stress-strain.wet_peak_record_ratio
      reading: the largest single record of tau over tau_m
      changed_because: >-
        the largest of some 2,500 noisy records lies 3 to 4 of their standard deviations above the
        mean whether or not there is a peak (15 % fluctuations make that 1.5 tau_m), so it judged the
        noise, not a peak. A peak in Fig. 9 is a rise and fall of tau before the steady state at
        ~ <d>: the largest mean over blocks of 0.1 <d> of shear distance sees such a feature (two or
        more blocks wide) while averaging the records' noise, and carries one steady block's scatter as
        its error, so a peak the noise could make is unresolved, not a pass or a fail
    compare: below
    value: 1.35
    why: the steady state fluctuates by 10 to 15 % in cells of 10^3 to 10^4 grains; a peak means a clear excess over that
    ci: false
    ci_why: "a 2 mm shear of a 14 mm cell has no steady state to tell a peak from noise"
  - id: fig9.common_rise
    quantity: tau (dry) up to which the dry and wet (w = 0.01) curves rise together, 300 Pa (Pa)
    source: Fig. 9 ("an initial elastic rise common to dry and wet", up to about 75 Pa)
    measure: stress-strain.common_rise
    previous:
      measure: stress-strain.common_rise_quarter
      reading: the curves part where they differ by more than a quarter of tau (dry) or 10 Pa
      changed_because: >-
        the paper's "rise common to dry and wet" ends where the wet curve starts to carry its cohesion,
        so the parting is judged against the steady wet-dry difference (half of it), not against tau
        itself, which made the reading depend on the level of tau rather than on the cohesion
    compare: relative
    value: 75
    tolerance: 0.5
    why: the paper reads the point where two noisy curves part by eye from a figure; half the value either way
    ci: false
    ci_why: "a 14 mm cell's curves are too noisy to part at a point"
  - id: fig9.steady_onset
    quantity: shear distance from which tau stays in its steady band (tau_m +- sd), over <d> (later of dry and wet)
    source: Fig. 9 ("the steady state is reached at delta_l ~ <d>")
    measure: stress-strain.steady_onset
    previous:
      measure: stress-strain.steady_onset_records
      reading: the first distance from which the 5-record moving mean of tau stays within tau_m +- sd
      changed_because: >-
        the paper's onset is a shear distance ("delta_l ~ <d>"), and a mean over 5 records spans
        whatever distance the recording interval makes of them (a profile recording 10 times as often
        smooths over a tenth of the distance and sees more excursions), so the window is now 0.1 <d> of
        shear distance, centred on each record (the reading before this one, where the 5-record mean
        first reached 90 % of tau_m, was a point on the rising side; a state is reached when tau stays)
    compare: absolute
    value: 1.0
    tolerance: 0.75
    why: the paper's "~ <d>" is an order of magnitude read from the figure; 0.25 to 1.75 <d> keeps it about one diameter
    ci: false
    ci_why: "a 2 mm shear of a 14 mm cell has no steady state"
  - id: fig17.initial_half
    quantity: early cohesion (tau above dry, 0.05-0.3 <d>) with half the bonds, over that with all of them
    source: Fig. 17 ("in the initial stages ... the cohesion is close to half")
    measure: half-bonds.initial_ratio
    compare: absolute
    value: 0.5
    tolerance: 0.25
    why: the early window holds few records of a rising, noisy curve; "close to half" is read from a figure
    ci: false
    ci_why: "the early-window cohesion of a few hundred grains is within their noise"
  - id: fig17.recovers
    quantity: steady-state share of the full cohesion less the early share, half the bonds removed, with its 95 % interval
    source: Fig. 17 ("it increases as the wet coordination number grows")
    measure: half-bonds.cohesion_recovers
    compare: above
    value: 0
    why: >-
      the paper states a rise, not its size; any rise passes, once its 95 % interval (the six means'
      block-averaged errors) lies above 0; a rise the errors cannot tell from none is unresolved
    ci: false
    ci_why: "the early-window cohesion of a few hundred grains is within their noise"
  - id: table2.c_th_measured
    quantity: c_th by Eq. cth with the runs' measured z, mu, phi, over the runs' c_m
    source: "Table II (Simulations: c_th 118 Pa against c_m 120 Pa)"
    measure: yield-loci.c_th_measured_over_c_m
    previous:
      measure: yield-loci.c_th_measured_over_largest_c
      reading: against the largest c, with z averaged from the point w_m against it
      changed_because: >-
        c_m is now the plateau c saturates at (fig10.c_m), and z is averaged over that plateau's water
        contents, the same saturated runs; the ratio carries the errors of mu, z and c_m
    compare: relative
    value: 1.0
    tolerance: 0.25
    why: the paper's own model meets its measurements within 25 % (GB1 438 against 350 Pa); 2 % for its simulations
    ci: false
    ci_why: "c_m of a 14 mm cell is not the paper's cell's (walls, few grains)"
  - id: fig10.c_m
    quantity: saturated Coulomb cohesion c_m (Pa)
    source: Fig. 10, Table II
    measure: yield-loci.c_m
    previous:
      measure: yield-loci.c_m_largest
      reading: the largest of the Mohr-Coulomb intercepts, with its own fit's interval
      changed_because: >-
        the largest of seven noisy intercepts is biased upwards by the noise's largest excursion
        (about 1.16 of their standard errors for the sweep's five saturated draws: +12 Pa at 10 Pa
        each), so it read the noise as cohesion. The paper's c_m is the level c "saturates to" (Fig. 10(b), Table II), so
        c_m is now that plateau: the inverse-variance-weighted mean of c over the water contents at and
        beyond w_m, with w_m read from the dry side (the smallest w whose c reaches 0.9 of the mean over
        every wetter w, itself left out so that a precise dry c cannot make the mean its own; a wetter
        c that dips stays in, since
        keeping only the c that reach the threshold would keep the high draws), and its standard
        error 1 / sqrt(sum 1 / sigma_c^2) at the Welch-Satterthwaite dof of the fits. A mean over the plateau rather than a fitted saturation
        curve c_m (1 - exp(-w / w_0)): the paper gives no law for the rise, and the sweep has two or
        three water contents below w_m, too few to fit w_0 and c_m with errors that mean anything
    compare: relative
    value: 120
    tolerance: 0.3
    why: Mohr-Coulomb intercepts from three stresses carry 10 to 20 Pa of standard error at these sizes
    ci: false
    ci_why: "Mohr-Coulomb fits of two stresses in a 14 mm cell are not the paper's cell's"
  - id: fig10.mu
    quantity: internal friction mu, mean over the water contents
    source: Table II (Simulations)
    measure: yield-loci.mu_mean
    compare: absolute
    value: 0.48
    tolerance: 0.08
    why: the slopes scatter by about 0.05 between water contents; 0.08 is that and the wall stresses' bias
    ci: false
    ci_why: "Mohr-Coulomb fits of two stresses in a 14 mm cell are not the paper's cell's"
  - id: fig10.w_m
    quantity: "saturation water content w_m: the smallest w from which every c reaches 0.9 c_m, with 95 % intervals on each c"
    source: Fig. 10 ("saturation at w_m ~ 0.001")
    measure: yield-loci.w_m
    previous:
      measure: yield-loci.w_m_largest_c
      reading: the same 95 % reading against 0.9 x the largest c
      changed_because: >-
        c_m is now the plateau c saturates at (fig10.c_m), not the largest c, so 0.9 c_m is 0.9 x that
        plateau; c - 0.9 c_m is a sum over the independent c's (a c inside the plateau counted once,
        with 1 - 0.9 of its weight), whose error and Welch-Satterthwaite dof follow from the fits'. (The
        reading before, every c within 2 standard errors of 0.9 c_m, gave way to 95 % intervals since
        2 standard errors are 95 % only for many dof: t = 12.71 at the one dof of three stresses.)
    compare: below
    value: 0.0011
    why: the sweep's water contents are 2e-4, 5e-4, 1e-3, 5e-3, 1e-2, 2e-2, 4.9e-2; saturation by 1e-3 means w_m <= 1e-3
    ci: false
    ci_why: "the test profile sweeps two water contents"
  - id: fig12.gap_fraction
    quantity: largest steady fraction of bonds across a gap, over the stresses at Fig. 12's water content (w = 0.01)
    source: Capillary law section, Fig. 12 ("always below 15 %")
    measure: coordination.gap_fraction_max
    previous:
      measure: yield-loci.gap_fraction_max
      reading: the largest over every yield-loci run, every water content; declared a conflict with the paper
      changed_because: >-
        the conflict was arithmetic on numbers of two states: the paper's z = 8 at w = 0.01 is the initial
        wet coordination (Fig. 16's caption: "the initial wet coordination number"), while Fig. 12 is
        measured during shear, where the paper reports "a regular fall-off of z^{c-}"; under 15 % of the
        bonds across a gap with at most the 6 contacts per grain of an isostatic frictionless packing
        needs z below 6 / 0.85 = 7.06 during shear, which a z falling from 8 reaches, so the paper does
        not contradict itself and the check judges again, at the water content of Fig. 12's discussion (w = 0.01: the text names none
        for Fig. 12, and w = 0.01 for its sheared wet sample, Fig. 9, and its z = 8)
    compare: below
    value: 0.15
    why: the paper's bound
    ci: false
    ci_why: "one snapshot of a few hundred bonds"
  - id: fig12.z_gap
    quantity: z^- in the steady state, mean over the stresses at Fig. 12's water content (w = 0.01)
    source: Fig. 12 ("only about one bond per particle")
    measure: coordination.z_gap_mean
    previous:
      measure: yield-loci.z_gap_mean
      reading: the mean over every yield-loci run, every water content; declared a conflict with the paper
      changed_because: >-
        the conflict set the paper's initial z = 8 (Fig. 16's caption: "the initial wet coordination
        number") against z^- during shear (Fig. 12); during shear z falls (the paper's "regular fall-off
        of z^{c-}"), and one gap bond per grain with at most the 6 contacts of an isostatic packing needs
        z at most 7 during shear, which a z falling from 8 reaches: no conflict, so the check judges again, at Fig. 12's water content (w = 0.01,
        as for fig12.gap_fraction)
    compare: absolute
    value: 1.0
    tolerance: 0.5
    why: "about one"
    ci: false
    ci_why: "one snapshot of a few hundred bonds"
  - id: fig13.alpha
    quantity: power-law exponent alpha of P(f_n) for 0.1 <f> < f_n < <f>
    source: Eq. force_pdf, Fig. 13
    measure: force-pdf.alpha
    previous:
      measure: yield-loci.pdf_alpha_at_paper_extent
      reading: the yield-loci case at w = 0.01 whose tensile extent f_0 / <f_n> is nearest the 3.06 the paper's exponents imply
      changed_because: >-
        the extent x0 = f_0 / <f_n> falls with sigma (f_0 is the bonds', <f_n> grows with the load), so
        "nearest the implied 3.06" picks the lowest stress whatever the runs measure: a rule, not a
        reading of the paper. The text names no stress for Fig. 13; the only stress it names for a
        simulation is 300 Pa (the captions of Figs. 9 and 17), with w = 0.01 for Fig. 9's wet sample, so
        that run (stress-strain, w = 0.01 at 300 Pa) is judged, and the exponent at every stress of
        w = 0.01 is given beside it with its 95 % interval (detail; the report's "Fig. 13 at every
        confining stress")
    compare: absolute
    value: 0.4
    tolerance: 0.15
    why: the paper gives one digit ("~0.4"); a snapshot of a few thousand bonds fits it to +-0.05
    ci: false
    ci_why: "a force distribution of a few hundred bonds"
  - id: fig13.beta
    quantity: exponential decay beta of P(f_n) for f_n > <f>
    source: Eq. force_pdf, Fig. 13
    measure: force-pdf.beta
    previous:
      measure: yield-loci.pdf_beta_at_paper_extent
      reading: the yield-loci case at w = 0.01 whose tensile extent f_0 / <f_n> is nearest the 3.06 the paper's exponents imply
      changed_because: >-
        the extent x0 = f_0 / <f_n> falls with sigma (f_0 is the bonds', <f_n> grows with the load), so
        "nearest the implied 3.06" picks the lowest stress whatever the runs measure: a rule, not a
        reading of the paper. The text names no stress for Fig. 13; the only stress it names for a
        simulation is 300 Pa (the captions of Figs. 9 and 17), with w = 0.01 for Fig. 9's wet sample, so
        that run (stress-strain, w = 0.01 at 300 Pa) is judged, and the exponent at every stress of
        w = 0.01 is given beside it with its 95 % interval (detail; the report's "Fig. 13 at every
        confining stress")
    compare: absolute
    value: 0.16
    tolerance: 0.15
    why: the paper gives one digit ("~0.16"); a snapshot of a few thousand bonds fits it to +-0.05
    ci: false
    ci_why: "a force distribution of a few hundred bonds"
  - id: fig13.gamma
    quantity: slope gamma of P(f_n) in f_n / <f> over the tensile range
    source: Eq. force_pdf, Fig. 13
    measure: force-pdf.gamma
    previous:
      measure: yield-loci.pdf_gamma_at_paper_extent
      reading: the yield-loci case at w = 0.01 whose tensile extent f_0 / <f_n> is nearest the 3.06 the paper's exponents imply
      changed_because: >-
        the extent x0 = f_0 / <f_n> falls with sigma (f_0 is the bonds', <f_n> grows with the load), so
        "nearest the implied 3.06" picks the lowest stress whatever the runs measure: a rule, not a
        reading of the paper. The text names no stress for Fig. 13; the only stress it names for a
        simulation is 300 Pa (the captions of Figs. 9 and 17), with w = 0.01 for Fig. 9's wet sample, so
        that run (stress-strain, w = 0.01 at 300 Pa) is judged, and the exponent at every stress of
        w = 0.01 is given beside it with its 95 % interval (detail; the report's "Fig. 13 at every
        confining stress")
    compare: absolute
    value: 0.15
    tolerance: 0.15
    why: the paper gives one digit ("~0.15"); the tensile window holds the fewest forces
    ci: false
    ci_why: "a force distribution of a few hundred bonds"
  - id: fig13.robust
    quantity: largest range of alpha, beta or gamma over the snapshots from <d> on (the case Fig. 13 is judged on)
    source: Fig. 13 ("robust during shear")
    measure: force-pdf.exponent_spread
    previous:
      measure: yield-loci.exponent_spread_at_paper_extent
      reading: the yield-loci case at w = 0.01 whose tensile extent is nearest the 3.06 the paper's exponents imply
      changed_because: >-
        "robust during shear" is said of the distribution Fig. 13 shows, and fig13.alpha, beta and gamma
        now judge the run at the one stress the text names for a simulation (300 Pa, w = 0.01: Fig. 9's
        wet sample) instead of the lowest stress the extent rule always picked, so robustness is
        judged on that same run
    compare: below
    value: 0.15
    why: a spread wider than the band each exponent is judged in would make a one-snapshot verdict a matter of luck
    ci: false
    ci_why: "a force distribution of a few hundred bonds"
  - id: fig14.strong_axis
    quantity: angle of the strong bonds' principal direction to the horizontal, vertical plane along the shear (deg)
    source: Fig. 14(b) ("longest axis oriented at 45 deg to the horizontal")
    measure: yield-loci.fabric_strong_axis
    compare: absolute
    value: 45
    tolerance: 15
    why: read off a polar diagram; 15 deg is a bin and a half of the paper's plot and the scatter of one snapshot
    ci: false
    ci_why: "polar diagrams of a few hundred bonds"
  - id: fig14.tensile_perpendicular
    quantity: angle between the tensile and the strong bonds' principal directions (deg)
    source: Fig. 14(b) ("perpendicular to that of strong compressive bonds")
    measure: yield-loci.fabric_tensile_to_strong
    compare: absolute
    value: 90
    tolerance: 20
    why: as above, for two axes
    ci: false
    ci_why: "polar diagrams of a few hundred bonds"
  - id: fig14.weak_isotropic
    quantity: anisotropy of weak bonds over that of strong bonds (vertical plane)
    source: Fig. 14(b) ("weak compressive bonds have a nearly isotropic distribution")
    measure: yield-loci.fabric_weak_over_strong
    compare: below
    value: 0.5
    why: '"nearly isotropic" against "pronounced anisotropy": at most half as anisotropic'
    ci: false
    ci_why: "polar diagrams of a few hundred bonds"
  - id: fig14.shear_plane_isotropic
    quantity: anisotropy of all bonds in the shear plane over that in the vertical plane
    source: Fig. 14(a) ("nearly isotropic along the shear plane")
    measure: yield-loci.fabric_shear_plane_over_vertical
    compare: below
    value: 0.5
    why: as above
    ci: false
    ci_why: "polar diagrams of a few hundred bonds"
  - id: text.methods_nearly_identical
    quantity: "|tau_m(method 1) - tau_m(method 2)| / tau_m(method 1)"
    source: Simulations, liquid redistribution ("nearly identical results")
    measure: method-compare.relative_difference
    compare: below
    value: 0.1
    why: the two runs' steady states fluctuate by 5 to 10 %; more than 10 % apart is not "nearly identical"
    ci: true
    ci_why: "both redistribution methods on one and the same sample: a difference is the method's, not the cell's"
  - id: table2.c_th
    quantity: c_th by Eq. cth from each card against Table II
    source: Table II
    measure: theory.c_th
    compare: card
    tolerance: 0.015
    why: >-
      Eq. cth is linear in s, and the cards' s match Table II's two-digit values within 0.8 % (0.796 for
      0.79); Table II also rounds c_th to three digits (118 for the 118.5 that s = 0.79 gives): 1.5 %
    ci: true
    ci_why: "Eq. cth from the material cards alone, no simulation"
  - id: speed.chosen_within
    quantity: worst change of c or mu that a chosen knob value (what the profile's manifests use) makes, over validation's tolerance for it
    source: workbench (issue 7, "the cheapest scene whose c and mu stay within the tolerances that validation/ holds")
    measure: speed-accuracy.chosen_over_tolerance
    compare: below
    value: 1
    why: >-
      1 is the tolerance itself (fig10.c_m's relative band for c, fig10.mu's absolute band for mu, read
      from this file): a chosen value moving c or mu by more would make the profile fail checks its
      study's reference scene passes
    ci: false
    ci_why: "judges the quick and paper profiles' savings; the test profile's study is one knob on a tiny cell"
