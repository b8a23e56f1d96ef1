set(DEMCHECK_REFERENCE_LINKS demcheck_parameterisation)  # inputs from the scenario physics, apart from the solver
