"""The published scaling laws of a collapsed granular column's deposit, for
the tutorials' setup and table scripts and their figures (bin/depositLawCurves
samples them for gnuplot), so that each does not carry its own copy. Lube et
al.'s plane laws are those of the solver's own
libsrc/postProcessing/DepositLaws, which surfaceSample writes to deposit.dat
(case.collapseTutorials checks that the two agree), and the axisymmetric
ones those of AxisymmetricDepositLaws (case.threeDimensions checks both at
a = 2); Lajeunesse et al.'s plane laws are used by the scripts only.

Plane (a = h0/l0, a column of length l0 against a back wall):
  Lube, Huppert, Sparks & Freundt 2005, Phys. Rev. E 72, 041301:
      (L - l0)/l0 = 1.2 a (a <= 1.8), 1.9 a^(2/3) (a >= 2.8), linear in a
      between (the paper gives no law there);
      H/l0 = a (a <= 1.15), a^(2/5) above;
  Lajeunesse, Monnier & Homsy 2005, Phys. Fluids 17, 103302:
      (L - l0)/l0 = 1.8 a (a < 3), 2.3 a^(2/3) above, the prefactors as fitted
      to their data by Lagree, Staron & Popinet 2011, J. Fluid Mech. 686
      (eq. 3.1; not checked against the primary text here);
      H/l0 = a (a < 0.7), proportional to a^(1/3) above (no prefactor given:
      taken continuous at 0.7, 0.7^(2/3) a^(1/3)).
Axisymmetric (a = h0/R0, a cylinder of radius R0):
  Lube, Huppert, Sparks & Hallworth 2004, J. Fluid Mech. 508 (abstract):
      (R - R0)/R0 = 1.24 a (a < 1.7), 1.6 a^(1/2) above;
  Lajeunesse, Mangeney-Castelnau & Vilotte 2004, Phys. Fluids 16:
      H/R0 = a (a <= 0.74), 0.74 above (as secondary sources give it;
      AxisymmetricDepositLaws.H says which)."""


# The aspect ratios where each law changes its piece.
LUBE_RUNOUT_BREAKS = (1.8, 2.8)
LUBE_HEIGHT_BREAK = 1.15
LAJEUNESSE_RUNOUT_BREAK = 3.0
LAJEUNESSE_HEIGHT_BREAK = 0.7
LUBE_AXISYMMETRIC_RUNOUT_BREAK = 1.7
LAJEUNESSE_AXISYMMETRIC_HEIGHT_BREAK = 0.74
# Every break of the plane laws and of the axisymmetric ones (where a figure must sample them).
PLANE_BREAKS = LUBE_RUNOUT_BREAKS + (LUBE_HEIGHT_BREAK, LAJEUNESSE_RUNOUT_BREAK, LAJEUNESSE_HEIGHT_BREAK)
AXISYMMETRIC_BREAKS = (LUBE_AXISYMMETRIC_RUNOUT_BREAK, LAJEUNESSE_AXISYMMETRIC_HEIGHT_BREAK)


def _positive(a):
    """a, or a ValueError unless it is a positive aspect ratio."""
    if not a > 0:
        raise ValueError("expected a positive aspect ratio, found %r" % (a,))
    return a


def lube_runout(a):
    """(L - l0)/l0 of Lube et al. 2005 at aspect ratio a."""
    low, high = LUBE_RUNOUT_BREAKS
    if _positive(a) <= low:
        return 1.2 * a
    if a >= high:
        return 1.9 * a ** (2.0 / 3.0)
    small, large = 1.2 * low, 1.9 * high ** (2.0 / 3.0)
    return small + (large - small) * (a - low) / (high - low)


def lube_height(a):
    """H/l0 of Lube et al. 2005 at aspect ratio a."""
    return a if _positive(a) <= LUBE_HEIGHT_BREAK else a ** 0.4


def lajeunesse_runout(a):
    """(L - l0)/l0 of Lajeunesse et al. 2005 (prefactors of Lagree et al. 2011) at aspect ratio a."""
    return 1.8 * a if _positive(a) < LAJEUNESSE_RUNOUT_BREAK else 2.3 * a ** (2.0 / 3.0)


def lajeunesse_height(a):
    """H/l0 of Lajeunesse et al. 2005, continuous at its break, at aspect ratio a."""
    b = LAJEUNESSE_HEIGHT_BREAK
    return a if _positive(a) < b else b ** (2.0 / 3.0) * a ** (1.0 / 3.0)


def lube_axisymmetric_runout(a):
    """(R - R0)/R0 of Lube et al. 2004 at aspect ratio a = h0/R0."""
    return 1.24 * a if _positive(a) < LUBE_AXISYMMETRIC_RUNOUT_BREAK else 1.6 * a ** 0.5


def lajeunesse_axisymmetric_height(a):
    """H/R0 of Lajeunesse et al. 2004 at aspect ratio a = h0/R0."""
    b = LAJEUNESSE_AXISYMMETRIC_HEIGHT_BREAK
    return a if _positive(a) <= b else b
