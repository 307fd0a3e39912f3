# Tests of engine/render: pictures, colours, layout, VTK files, snapshot checks.
sandpile_add_test(test_render
  SOURCES
    release_font_caches_at_exit.cpp
    test_colour.cpp
    test_particle_dump.cpp
    test_picture_layout.cpp
    test_pile_picture.cpp
    test_snapshot_check.cpp
    test_text_file.cpp
    test_vtk_reader.cpp
    test_vtk_writer.cpp
  LIBS sandpile_render
  LABELS engine)
