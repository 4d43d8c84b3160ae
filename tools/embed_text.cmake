# Turns a text file into a C++ header holding it as one raw string literal, so the corca binary
# carries the replay viewer page and needs no data files next to it. Run with -DIN, -DOUT, -DNAME.
file(READ "${IN}" content)
file(WRITE "${OUT}" "// Generated from ${IN} by tools/embed_text.cmake; do not edit.\n#pragma once\n"
     "inline constexpr char ${NAME}[] = R\"corca_embed(${content})corca_embed\";\n")
