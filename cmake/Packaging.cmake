# The Debian package, acrl-studio_VERSION_amd64.deb: `cpack -G DEB` in build/ (or
# ./dev.sh package). Everything the package holds is installed in the component "runtime", and
# CPack packs that component alone; the programs' own rules are in app/cli and app/studio.
#
#   /usr/bin                        acrl-studio, acrl-cli
#   /usr/share/acrl-studio          models/nao_arms.json (the built-in Nao arm, a starting point
#                                   for --model FILE) and myo-readings/ (the Myo recordings, to
#                                   replay with --emg file:PATH), with their README and LICENSE
#   /usr/share/applications         io.github.acrl_studio.desktop
#   /usr/share/metainfo             io.github.acrl_studio.metainfo.xml (AppStream)
#   /usr/share/icons/hicolor        acrl-studio.svg, and PNGs at 16 to 256 px rendered from it
#   /usr/share/man/man1             acrl-cli.1.gz, acrl-studio.1.gz (from the target cli_reference)
#   /usr/share/bash-completion      completions/acrl-cli (from the target cli_reference)
#   /usr/share/doc/acrl-studio      copyright (DEP-5: the project's and the recordings' licences),
#                                   changelog.gz
#
# The programs need none of these at run time (the model, the translations and the consent
# forms are built into them), so the installed programs never look for the build tree.
# tests/package/test_package.sh builds, checks, installs, runs and removes the package; it reads
# the list of files the package must hold from ${CMAKE_BINARY_DIR}/packaging/expected_files.txt,
# written at the end of the configuration (acrl_package_cli_reference below).

set(_pkg ${PROJECT_SOURCE_DIR}/packaging)
set(_out ${CMAKE_BINARY_DIR}/packaging)
set(_data ${CMAKE_INSTALL_DATADIR}/acrl-studio)
set(_doc ${CMAKE_INSTALL_DATADIR}/doc/acrl-studio)
set(_expected bin/acrl-studio bin/acrl-cli)

# data
install(FILES ${PROJECT_SOURCE_DIR}/models/nao_arms.json DESTINATION ${_data}/models
        COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/myo-readings DESTINATION ${_data}
        COMPONENT runtime)
list(APPEND _expected ${_data}/models/nao_arms.json ${_data}/myo-readings/LICENSE
     ${_data}/myo-readings/21547-1/1.txt)

# the desktop entry and the AppStream metainfo
install(FILES ${_pkg}/io.github.acrl_studio.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES ${_pkg}/io.github.acrl_studio.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)
list(APPEND _expected ${CMAKE_INSTALL_DATADIR}/applications/io.github.acrl_studio.desktop
     ${CMAKE_INSTALL_DATADIR}/metainfo/io.github.acrl_studio.metainfo.xml)

# the icon: the SVG, and the PNG sizes of the hicolor theme rendered from it (librsvg2-bin)
set(_icons ${CMAKE_INSTALL_DATADIR}/icons/hicolor)
set(_svg ${_pkg}/icons/acrl-studio.svg)
install(FILES ${_svg} DESTINATION ${_icons}/scalable/apps COMPONENT runtime)
list(APPEND _expected ${_icons}/scalable/apps/acrl-studio.svg)
find_program(ACRL_RSVG_CONVERT rsvg-convert)
if(ACRL_RSVG_CONVERT)
  set(_pngs)
  foreach(size 16 32 48 64 128 256)
    set(_png ${_out}/icons/${size}x${size}/acrl-studio.png)
    add_custom_command(OUTPUT ${_png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${_out}/icons/${size}x${size}
      COMMAND ${ACRL_RSVG_CONVERT} --width=${size} --height=${size} --output=${_png} ${_svg}
      DEPENDS ${_svg} COMMENT "Rendering the ${size}x${size} icon" VERBATIM)
    install(FILES ${_png} DESTINATION ${_icons}/${size}x${size}/apps COMPONENT runtime)
    list(APPEND _pngs ${_png})
  endforeach()
  add_custom_target(package_icons ALL DEPENDS ${_pngs})
else()
  message(STATUS "rsvg-convert not found (Debian: librsvg2-bin): the package will lack its PNG "
                 "icons, and the package test fails")
endif()
foreach(size 16 32 48 64 128 256)
  list(APPEND _expected ${_icons}/${size}x${size}/apps/acrl-studio.png)
endforeach()

# the licences and the Debian changelog (a native package: changelog.gz)
add_custom_command(OUTPUT ${_out}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -E copy ${_pkg}/changelog ${_out}/changelog
  COMMAND gzip -9nf ${_out}/changelog
  DEPENDS ${_pkg}/changelog COMMENT "Compressing the Debian changelog" VERBATIM)
add_custom_target(package_changelog ALL DEPENDS ${_out}/changelog.gz)
install(FILES ${_pkg}/copyright ${_out}/changelog.gz DESTINATION ${_doc} COMPONENT runtime)
list(APPEND _expected ${_doc}/copyright ${_doc}/changelog.gz)
set(ACRL_PACKAGE_EXPECTED ${_expected})

# man pages and bash completion: written by the target cli_reference from the definitions
# behind --help; the man pages are installed gzipped (-n: no name or time stamp, so that the
# package is the same from one build to the next). Deferred to the end of the top-level
# CMakeLists.txt, so that cli_reference is seen wherever it is defined; the list of the files the
# package must hold is written then too.
function(acrl_package_cli_reference)
  set(_expected ${ACRL_PACKAGE_EXPECTED})
  if(TARGET cli_reference)
    set(_man ${CMAKE_BINARY_DIR}/share/man/man1)
    set(_completion ${CMAKE_BINARY_DIR}/share/bash-completion/completions/acrl-cli)
    # gzip runs at every build: two small files, and always from cli_reference's latest pages
    add_custom_target(package_man_pages ALL
      COMMAND gzip -9nkf ${_man}/acrl-cli.1 ${_man}/acrl-studio.1
      BYPRODUCTS ${_man}/acrl-cli.1.gz ${_man}/acrl-studio.1.gz
      COMMENT "Compressing the man pages" VERBATIM)
    add_dependencies(package_man_pages cli_reference)
    install(FILES ${_man}/acrl-cli.1.gz ${_man}/acrl-studio.1.gz
            DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
    install(FILES ${_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
            COMPONENT runtime)
    list(APPEND _expected ${CMAKE_INSTALL_MANDIR}/man1/acrl-cli.1.gz
         ${CMAKE_INSTALL_MANDIR}/man1/acrl-studio.1.gz
         ${CMAKE_INSTALL_DATADIR}/bash-completion/completions/acrl-cli)
  endif()
  list(JOIN _expected "\n" _text)
  file(WRITE ${CMAKE_BINARY_DIR}/packaging/expected_files.txt "${_text}\n")
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL acrl_package_cli_reference)

# CPack: one package, the component "runtime", its dependencies computed by dpkg-shlibdeps
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME acrl-studio)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "ACRL Studio maintainers")
set(CPACK_PACKAGE_CONTACT
    "ACRL Studio maintainers <maintainers@users.noreply.acrlstudio.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "interactive actor-critic reinforcement learning user studies")
# the synopsis is the summary above; this is the extended description below it
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "ACRL Studio runs user studies in which an actor-critic agent learns to move a
simulated Nao robot's left elbow so that it mirrors the right elbow, while a
participant gives the control signal with a Myo EMG armband and shapes the
agent with REWARD and PUNISH buttons (Mathewson and Pilarski, 2017). It keeps
a study database with a consent workflow, shows live plots and reviews
sessions offline. acrl-cli runs batches, sweeps, reports and power analyses
headless.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_BINARY_DIR};${PROJECT_NAME};runtime;/")
set(CPACK_STRIP_FILES ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
    GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt loads these as plugins or data, which dpkg-shlibdeps cannot see: the SQLite driver of the
# study database; Qt's own translations (OK, Cancel, the file dialog) and a font for the
# figures; BlueZ for the Myo armband
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bluez")
include(CPack)
