# Programs outside the gyrowec tree, built against an installed gyrowec
# through find_package (used by tools/check-install.sh).
cmake_minimum_required(VERSION 3.25)
project(gyrowec_consumer C)
find_package(gyrowec 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE gyrowec::gyrowec m)
if(TARGET gyrowec::gyrowec_f)
  add_executable(consumer_f consumer_f.c)
  target_link_libraries(consumer_f PRIVATE gyrowec::gyrowec_f m)
endif()
