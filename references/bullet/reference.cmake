# Bullet, linked in process: Debian's float64 build (btScalar = double).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
set(DEMCHECK_REFERENCE_LINKS demcheck_parameterisation PkgConfig::BULLET)
