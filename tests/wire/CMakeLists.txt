coop_add_test(wire_codec_test codec_test.cpp LIBS coop::firmware coop::linux)
coop_add_test(wire_key_file_test key_file_test.cpp LIBS coop::linux)
coop_add_test(wire_sodium_authenticator_test sodium_authenticator_test.cpp LIBS coop::linux)
add_subdirectory(fuzz)
