"""CasADi problems over a pump design: mass redistribution (:mod:`.mass`), its speed-robust and
chance-constrained forms (:mod:`.robust`)."""

from .mass import (OBJECTIVES, MassConstraints, MassOptimisation, casadi_epsilon_crit, optimise_mass,
                   optimise_mass_batch)
from .robust import optimise_mass_robust

__all__ = ["OBJECTIVES", "MassConstraints", "MassOptimisation", "casadi_epsilon_crit", "optimise_mass",
           "optimise_mass_batch", "optimise_mass_robust"]
