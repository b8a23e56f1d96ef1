set(DEMCHECK_REFERENCE_LINKS demcheck_parameterisation)  # effective values of what the script gives YADE (given.cpp)
