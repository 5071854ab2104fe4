vw_add_test(vw_direction_finder_test
  SOURCES df_bearing_model_test.cpp df_sentence_test.cpp
  LIBS vw::direction_finder)
