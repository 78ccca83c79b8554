# server/parallel: the thread budget every parallel loop and background task runs on (issue 20). A leaf:
# the standard library only, so that every other module may use it.
add_library(synopset_parallel
  src/thread_budget.cpp
  src/parallel_for.cpp
)
add_library(synopset::parallel ALIAS synopset_parallel)
target_include_directories(synopset_parallel PUBLIC include PRIVATE src)
target_link_libraries(synopset_parallel PUBLIC Threads::Threads)
