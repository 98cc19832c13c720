# Every dependency comes from a Debian 12 package (dev.sh installs them) and is
# found through its own CMake config package or pkg-config. Configuring fails early, with
# CMake's message naming the package, if one is missing.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS
  Core Widgets PrintSupport Bluetooth Sql Concurrent Test LinguistTools)
find_package(QCustomPlotQt6 REQUIRED)
find_package(Simbody REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

if(ACRL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ACRL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Eigen as a SYSTEM include, so its headers never trip our -Werror.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_eigen_inc}")
