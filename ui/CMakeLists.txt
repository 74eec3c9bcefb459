# Touch widgets (toolbox, timeline bar) laid out from data; GL-free, so it is tested
# without a context. The JSON files are built into the library (no data dir needed).

# bs_embed_files(<out_var> <function> <header> <base_dir> <files...>): generates a .cpp
# holding the files (ui/embed_files.cmake), regenerated when any of them changes.
function(bs_embed_files out_var function header base_dir)
  string(MAKE_C_IDENTIFIER "${function}" _id)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/${_id}.cpp)
  set(_deps "")
  foreach(_f IN LISTS ARGN)
    list(APPEND _deps ${base_dir}/${_f})
  endforeach()
  string(REPLACE ";" "|" _files "${ARGN}")
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_out} -DFUNCTION=${function} -DHEADER=${header}
            -DBASE_DIR=${base_dir} "-DFILES=${_files}" -P ${BIOSKETCH_SOURCE_DIR}/ui/embed_files.cmake
    DEPENDS ${_deps} ${BIOSKETCH_SOURCE_DIR}/ui/embed_files.cmake
    COMMENT "Embedding ${function}"
    VERBATIM)
  set(${out_var} ${_out} PARENT_SCOPE)
endfunction()

bs_embed_files(BS_UI_EMBEDDED bs::ui::embedded_ui_file ui/embedded_ui.hpp
  ${CMAKE_CURRENT_SOURCE_DIR} layout.json theme.json icons.json)

add_library(bs_ui
  ui.cpp
  ui_spec.cpp
  text.cpp
  glyph_atlas.cpp
  font_lookup.cpp
  utf8.cpp
  ${BS_UI_EMBEDDED}
)
# Headers are included as "ui/ui.hpp": the include root is the repository root.
target_include_directories(bs_ui PUBLIC ${BIOSKETCH_SOURCE_DIR})
target_link_libraries(bs_ui PUBLIC bs_edit bs_draw bs_input bs_sketch bs_core
  PRIVATE PkgConfig::FREETYPE PkgConfig::HARFBUZZ PkgConfig::FONTCONFIG)
