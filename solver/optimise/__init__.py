"""CasADi problems over a pump design: mass redistribution (:mod:`.mass`), its robust forms."""

from .mass import (OBJECTIVES, MassConstraints, MassOptimisation, casadi_epsilon_crit, optimise_mass,
                   optimise_mass_batch)

__all__ = ["OBJECTIVES", "MassConstraints", "MassOptimisation", "casadi_epsilon_crit", "optimise_mass",
           "optimise_mass_batch"]
