# The Debian package: `./run.sh package`, or `cpack --config build/CPackConfig.cmake` after a build,
# writes build/magbench_VERSION_ARCH.deb. Checked by lintian (packaging/README.md).
set(MAGBENCH_PACKAGE_MAINTAINER "The MagBench developers <developers@magbench.org>"
    CACHE STRING "The Maintainer of the Debian package")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME magbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The MagBench developers")
set(CPACK_PACKAGE_CONTACT ${MAGBENCH_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_MAGBENCH_STRIP ${CMAKE_STRIP}) # for StripNotes.cmake (CPack passes on CPACK_*)
set(CPACK_PRE_BUILD_SCRIPTS ${CMAKE_CURRENT_LIST_DIR}/StripNotes.cmake)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # magbench_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${MAGBENCH_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
# The libraries the programs link, found by dpkg-shlibdeps; then what they load or read without
# linking it: Qt's platform plugins (xcb, offscreen; Wayland's is qt6-wayland, recommended), its
# SQLite driver (the calibration
# history), its own Chinese translations, and the fonts the window and the certificate use
# (DejaVu Sans for every sign, Noto CJK for Chinese).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "qt6-qpa-plugins, libqt6sql6-sqlite, qt6-translations-l10n, fonts-dejavu-core, fonts-noto-cjk")
# A PostgreSQL history (--db postgresql://...) needs Qt's driver for it.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libqt6sql6-psql")
# A Wayland desktop runs the window natively with Qt's Wayland plugin (else through XWayland).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "calibration workstation for triaxial magnetometers")
# The extended description, after the summary; a blank line becomes Debian's " ." paragraph break.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "MagBench calibrates triaxial magnetometers with the error model Y = C*P*B + Q
(sensitivity, non-orthogonality, zero offset) and shows how those errors turn
the sensor's own shaking into spurious field changes, the shake error.

The window (magbench) connects a magnetometer over a serial port, or the
built-in simulated one, guides the operator through the rotations until the
orientations cover the sphere, plots the raw and corrected field magnitude and
the shake error live, fits the model ladder with uncertainties and pass/fail
quality gates, keeps calibration profiles in a history database, writes them
into the device or exports them for its firmware, and prints a calibration
certificate. The command line (magbench-cli) does the same jobs headless.

The World Magnetic Model 2025 is included for the bench's reference field.
English and Simplified Chinese.")

include(CPack)
