# Render and end-to-end tests (libqmap's unit tests live beside its code).
if(QMAP_BUILD_POVRAY)
  add_subdirectory(render)   # stock comparisons, tone, marks, coherence, threads, errors
  add_subdirectory(scenes)   # the style library and the figure scenes
  add_subdirectory(farm)     # animations through a local Slurm cluster
  add_subdirectory(bench)    # bench/aa.sh in its smoke mode
  add_subdirectory(docs)     # the docs' first scenes render as written
endif()

# Sanitizer builds, memory bounds, many Q-maps, I/O restrictions (POV-Ray parts check
# QMAP_BUILD_POVRAY themselves).
add_subdirectory(hardening)
add_subdirectory(install)  # cmake --install, relocated; the Debian package
add_subdirectory(editors)  # editor support generated from the keyword list
add_subdirectory(patches)  # the patch series' rules: one concern a patch, no line rewritten
