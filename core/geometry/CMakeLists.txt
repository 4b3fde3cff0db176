# CGAL is confined to this target: plain-data API, no Trilinos headers (KLU2's macros break CGAL).
find_package(CGAL REQUIRED)
mesofrac_add_library(geometry
  SOURCES src/power_tessellation.cpp
  PUBLIC_DEPS "")
target_link_libraries(mesofrac_geometry PRIVATE CGAL::CGAL)
