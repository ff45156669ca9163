# Language-directed skill selection. csi_language: WordNet, the built-in lexical backend, the
# selector and the tokenizers (no libtorch); csi_language_nli: the TorchScript NLI backend.
add_library(csi_language STATIC wordnet.cpp lexical_entailment.cpp skill_selector.cpp tokenizer.cpp)
target_link_libraries(csi_language PUBLIC csi_core csi_formats nlohmann_json::nlohmann_json)

add_library(csi_language_nli STATIC nli_entailment.cpp)
target_compile_options(csi_language_nli PUBLIC ${TORCH_CXX_FLAGS})
target_link_libraries(csi_language_nli PUBLIC csi_language ${TORCH_LIBRARIES})
