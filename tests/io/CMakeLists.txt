set(io_test_sources
  bvh_corpus_test.cpp
  bvh_data_test.cpp
  bvh_reader_test.cpp
  bvh_writer_test.cpp
  clip_load_progress_test.cpp
  fbx_writer_test.cpp
  hostile_files_test.cpp
  tiny_bvh_test.cpp
)
choros_add_test(test_io SOURCES ${io_test_sources} DEPS choros::io)
