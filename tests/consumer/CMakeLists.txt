# Programs outside the gyrowec tree, built against an installed gyrowec
# through find_package (used by tools/check-install.sh).
cmake_minimum_required(VERSION 3.25)
project(gyrowec_consumer C)
find_package(gyrowec 0.1 REQUIRED)
# every installed target: shared and static, double and float
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE gyrowec::gyrowec m)
add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE gyrowec::gyrowec_static m)
if(TARGET gyrowec::gyrowec_f)
  add_executable(consumer_f consumer_f.c)
  target_link_libraries(consumer_f PRIVATE gyrowec::gyrowec_f m)
  add_executable(consumer_f_static consumer_f.c)
  target_link_libraries(consumer_f_static PRIVATE gyrowec::gyrowec_f_static m)
endif()
