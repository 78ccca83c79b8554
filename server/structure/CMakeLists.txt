# server/structure: atomistic structures of a frame for other tools (issue 24): the level-7 atoms as the
# renderer places them, chains, residues and B-factors, written as PDB or mmCIF. Pure code: no GL calls,
# no Beast, no JSON. The writers see only the plain Structure; building one uses the scene pipeline.
add_library(synopset_structure
  src/structure.cpp
  src/pdb_writer.cpp
  src/mmcif_writer.cpp
  src/frame_structure.cpp
)
add_library(synopset::structure ALIAS synopset_structure)
target_include_directories(synopset_structure PUBLIC include PRIVATE src)
target_link_libraries(synopset_structure PUBLIC synopset::scene synopset::analysis glm::glm)
