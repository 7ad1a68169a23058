add_executable(TestPsiCore TestPsiCore.cxx)
target_link_libraries(TestPsiCore PRIVATE PPICore)
target_compile_options(TestPsiCore PRIVATE ${ppi_warnings})
add_test(NAME TestPsiCore
  COMMAND TestPsiCore "${PPI_PSI_DIR}/psi_vectors.csv" "${PPI_PSI_DIR}/segment_vectors.csv")
