# cmake -DMSG_DIR=dir -DOUTPUT=file -P concat_msgs.cmake
# Joins every dir/*.msg into one text in the ros2msg dependency format: each
# file preceded by a line of 80 '=' and "MSG: shoal_msgs/<Name>", so the
# observer can build the MCAP schema of any shoal message from the package.
foreach(var MSG_DIR OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "concat_msgs.cmake: ${var} is not set")
  endif()
endforeach()
file(GLOB msg_files "${MSG_DIR}/*.msg")
list(SORT msg_files)
string(REPEAT "=" 80 rule)
set(text "")
foreach(f IN LISTS msg_files)
  get_filename_component(name "${f}" NAME_WE)
  file(READ "${f}" body)
  string(APPEND text "${rule}\nMSG: shoal_msgs/${name}\n${body}")
endforeach()
file(WRITE "${OUTPUT}.tmp" "${text}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
