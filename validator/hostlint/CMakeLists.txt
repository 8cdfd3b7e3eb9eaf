fiatlux_library(hostlint SOURCES lexer.cc lexer_langs.cc lang_rewrite.cc preprocess.cc
                                 token_stream.cc names.cc gl_types.cc scanner.cc scanner_calls.cc
                                 scanner_programs.cc programs.cc match.cc check.cc
                                 check_never_set.cc declarations.cc catalog.cc sources.cc
                DEPS fiatlux_lint fiatlux_spec fiatlux_frontend fiatlux_common)
