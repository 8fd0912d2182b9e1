# ---- YAML case files (included by tests/CMakeLists.txt)

# every demo converts and reads back to the same model; the committed
# cases/CaseN/CaseN.yaml are that conversion
sph_test_program(test_yaml_roundtrip LABEL gen LIBS sphgenlib ARGS ${SPH_CASES})

# the generated files are the Case file's, byte for byte
foreach(n 1 2 3 4 6 7 8)
  sph_test(yaml_gen_Case${n} LABEL gen
           COMMAND bash ${SCRIPTS}/yaml_gen_compare.sh $<TARGET_FILE:sphgen>
                   ${SPH_CASES}/Case${n}/Case${n}.txt)
endforeach()
# the legacy's synthetic inputs, through YAML
sph_test(yaml_synthetic LABEL gen
         COMMAND bash ${SCRIPTS}/yaml_synthetic.sh $<TARGET_FILE:sphgen>
                 ${SPH_LEGACY_DIR}/gen-synthetic)
# a case's physics: section (issue 15): PHYSICS beside INDAT, sph_options.h,
# --to-yaml, and no stale PHYSICS from an earlier generation
sph_test(physics_gen LABEL gen
         COMMAND bash ${SCRIPTS}/physics_gen.sh $<TARGET_FILE:sphgen>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/physics_fourtakas.yaml
                 ${SPH_CASES}/Case1/Case1.yaml ${SPH_CASES}/Case1/Case1.txt)
# domain.boundary_layers (issue 15): thicker walls on the legacy's lattice
sph_test(boundary_layers LABEL gen
         COMMAND bash ${SCRIPTS}/boundary_layers.sh $<TARGET_FILE:sphgen>
                 ${SPH_CASES}/Case1/Case1.yaml)
sph_test(yaml_usage LABEL errors
         COMMAND bash ${SCRIPTS}/yaml_usage.sh $<TARGET_FILE:sphgen> ${SPH_CASES}/Case1/Case1.txt)

# malformed YAML: exit 2, "file:line:column: key: expected ..., got ...", no
# files. Each entry: name|line:column|what the message must say (a regex).
# The files are cases/Case1/Case1.yaml with one fault each (the same line
# numbers); the column is that of the offending key or value, or, for a
# syntax error, the position libyaml reports.
set(yaml_bad
  # one of each class of error
  "unknown_key|5:3|options\\.kernal: expected a key of 'options' \\(start, kernel, .*\\), got 'kernal'$"
  "string_for_number|26:7|domain\\.dx: expected a real number, got 'fine'$"
  "enum_out_of_range|16:13|options\\.boundary: expected 1 \\(repulsive\\) or 2 \\(dynamic\\), got '7'$"
  "not_positive|41:8|time\\.end: expected a number > 0, got '-3\\.0'$"
  "wrong_node_type|29:13|domain\\.periodic: expected a mapping \\(indented 'key: value' lines\\), got a list$"
  "duplicate_key|27:3|domain\\.dx: expected each key once, got 'dx' a second time \\(first at 26:3\\)$"
  "missing_key|41:3|time\\.dt: expected a real number \\(a required key\\), got nothing$"
  "syntax_error|25:2|YAML syntax error: did not find expected key \\(while parsing a block mapping at 3:1\\)$"
  "real_for_integer|8:18|options\\.filter_period: expected an integer, got '2\\.5'$"
  "bad_list_item|39:49|fluid\\.regions\\[1\\]\\.zmax: expected a real number, got 'high'$"
  "empty_file|1:1|expected a mapping of case keys \\(options, domain, \\.\\.\\.\\), got an empty file$"
  # what else a reader meets: YAML features a case file does not use, and
  # values that do not fit
  "non_mapping_top|3:1|case: expected a mapping of case keys \\(options, domain, \\.\\.\\.\\), got a list$"
  "two_documents|50:1|expected one YAML document, got a second one$"
  "alias|27:7|expected a value, got the alias '\\*h' \\(anchors and aliases are not supported"
  "tag|26:7|expected a value without a tag, got the tag 'tag:yaml\\.org,2002:float'"
  "tab|25:1|YAML syntax error: found character that cannot start any token: a tab \\(YAML indents with spaces only\\)"
  "unclosed_quote|5:11|YAML syntax error: found unexpected end of stream at 50:1 \\(while scanning a quoted scalar that starts here\\)$"
  "huge_number|24:11|domain\\.length: expected a real number that fits a float .*, got '1e999'$"
  "int_overflow|8:18|options\\.filter_period: expected an integer from -2147483648 to 2147483647, got '99999999999'$"
  "nan|26:7|domain\\.dx: expected a number > 0, got '\\.nan'$"
  "long_number|26:7|domain\\.dx: expected a real number of at most 100 characters, got '0\\.0333+\\.\\.\\.'$"
  "long_key|29:3|expected a key of 'domain' \\(geometry, .*\\), got 'pe{39}\\.\\.\\.'$"
  "long_key_libyaml|29:3|YAML syntax error: expected a key of at most 1024 characters, got a longer one"
  "deep|30:39|expected at most 32 levels of nesting, got more$"
  # the physics beyond the legacy: tests/data/physics_fourtakas.yaml with one
  # fault each (that file's line numbers)
  "physics_bad_member|22:22|physics\\.density_diffusion: expected one of none, molteni, fourtakas, antuono, got 'fourtakis'$"
  "physics_coefficient_alone|23:28|physics\\.density_diffusion_delta: expected it only with a density diffusion other than none \\(physics\\.density_diffusion\\), got '0\\.2'$"
)
foreach(b IN LISTS yaml_bad)
  string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" whole "${b}")
  set(name "${CMAKE_MATCH_1}")
  set(loc "${CMAKE_MATCH_2}")
  set(regex "${CMAKE_MATCH_3}")
  sph_test(yaml_bad_${name} LABEL errors
           COMMAND bash ${SCRIPTS}/yaml_bad.sh $<TARGET_FILE:sphgen>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/yaml_bad/${name}.yaml ${loc} "${regex}")
endforeach()
