# man spax and man spax-COMMAND, made at build time by pandoc from the manual's pages in docs/cli/
# (the same text users read on the web), so the two cannot differ. docs/cli/README.md's table
# says which page documents which command; each command's first word gets a man page.
find_program(SPAX_PANDOC pandoc)
if(NOT SPAX_PANDOC)
  message(WARNING "pandoc not found (Debian: pandoc): no man pages")
  return()
endif()
set(spax_man_dir ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_MANDIR}/man1)
set(spax_docs ${PROJECT_SOURCE_DIR}/docs/cli)
file(STRINGS ${spax_docs}/README.md spax_rows REGEX "^\\| `spax [a-z-]+")
set(spax_man_pages)
function(spax_man_page name title source)
  set(out ${spax_man_dir}/${name}.1)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${spax_man_dir}
    COMMAND ${SPAX_PANDOC} --standalone --to man --from gfm --metadata title=${title} --metadata section=1
            --metadata header=spax --metadata footer=spax-${PROJECT_VERSION} ${source} -o ${out}
    DEPENDS ${source} VERBATIM)
  set(spax_man_pages ${spax_man_pages} ${out} PARENT_SCOPE)
endfunction()
spax_man_page(spax SPAX ${spax_docs}/README.md)
set(spax_done)
foreach(row IN LISTS spax_rows)
  string(REGEX MATCH "^\\| `spax ([a-z-]+)[^|]*\\| \\[[^]]*\\]\\(([a-z-]+\\.md)\\)" _ "${row}")
  set(command ${CMAKE_MATCH_1})
  set(page ${CMAKE_MATCH_2})
  if(command AND NOT command IN_LIST spax_done)
    list(APPEND spax_done ${command})
    string(TOUPPER "spax-${command}" title)
    spax_man_page(spax-${command} ${title} ${spax_docs}/${page})
  endif()
endforeach()
add_custom_target(spax_man ALL DEPENDS ${spax_man_pages})
install(DIRECTORY ${spax_man_dir} DESTINATION ${CMAKE_INSTALL_MANDIR})
