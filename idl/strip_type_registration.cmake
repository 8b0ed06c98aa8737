# cmake -DGEN_DIR=DIR -DNAMES=common,sensor_view,... -P strip_type_registration.cmake
#
# fastddsgen -typeobject makes every constructor of a generated struct call
# register<name>Types(), which writes the process-wide TypeObjectFactory of
# Fast DDS 2.9.1. That factory writes some of its maps without its mutex
# (TypeObjectFactory::add_type_identifier), so structs constructed on several
# threads at once (a listener taking a sample while the main thread builds a
# command) can corrupt it, and every construction (each element of a
# sequence) pays about twenty map look-ups. shoal registers the type objects
# once instead, before its first participant exists
# (shoal::wire::register_type_objects), and this script removes the calls.
string(REPLACE "," ";" names "${NAMES}")
foreach(name IN LISTS names)
  set(file ${GEN_DIR}/${name}.cxx)
  file(READ ${file} text)
  set(call "    // Just to register all known types\n    register${name}Types();\n")
  string(FIND "${text}" "${call}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${file}: no register${name}Types() call in a constructor; fastddsgen changed its output")
  endif()
  string(REPLACE "${call}" "" text "${text}")
  file(WRITE ${file} "${text}")
endforeach()
