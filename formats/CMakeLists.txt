add_library(spax_formats atomic_file.cpp text_lines.cpp numeric_csv.cpp spectra_csv.cpp cgats.cpp spectra_file.cpp)
target_link_libraries(spax_formats PUBLIC spax_spectral spax_render)
