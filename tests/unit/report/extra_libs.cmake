# The report tests also read specs, decode PNGs with libpng and build synthetic probes.
find_package(PNG REQUIRED)
target_link_libraries(unit_report PRIVATE fiatlux_spec fiatlux_probes fiatlux_model PNG::PNG)
