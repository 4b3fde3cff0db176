# Installation and the find_package(mesofrac) package.
include(CMakePackageConfigHelpers)

install(TARGETS mesofrac_io mesofrac_stochastic mesofrac_geometry mesofrac_core mesofrac_input mesofrac_coupling mesofrac_run mesofrac_study mesofrac_identify
                mesofrac_teuchos mesofrac_hdf5 mesofrac_trilinos
        EXPORT mesofracTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT mesofracTargets NAMESPACE mesofrac:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mesofrac)
export(EXPORT mesofracTargets NAMESPACE mesofrac:: FILE ${PROJECT_BINARY_DIR}/mesofracTargets.cmake)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mesofracConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mesofracConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mesofrac)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mesofracConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mesofracConfig.cmake ${PROJECT_BINARY_DIR}/mesofracConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mesofrac)
