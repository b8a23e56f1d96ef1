set(DEMCHECK_REFERENCE_LINKS demcheck_parameterisation)  # the closed forms share the effective values and coefficients
