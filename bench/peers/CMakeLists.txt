# Side-by-side peers (issue 7, bench/peers/README.md): Bullet's box dominoes for run_peers.py.
# Only the `bench_peers` target builds them (EXCLUDE_FROM_ALL): `all`, `tests` and
# ./scripts/test.sh neither need Bullet nor build it. Bullet: Debian's libbullet-dev
# (CMake's FindBullet module; single precision, Bullet's default).
add_custom_target(bench_peers)
add_dependencies(bench_peers domino_run)
find_package(Bullet QUIET)
if(BULLET_FOUND)
  add_executable(bullet_dominoes EXCLUDE_FROM_ALL bullet_dominoes.cpp)
  target_include_directories(bullet_dominoes SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
  # the core only for its wave-speed definition (metrics.h), so that V_i is computed one way
  target_link_libraries(bullet_dominoes domino_sim_core ${BULLET_LIBRARIES})
  target_compile_options(bullet_dominoes PRIVATE -Wall -Wextra)
  add_dependencies(bench_peers bullet_dominoes)
else()
  message(STATUS "bench/peers: Bullet not found (Debian: libbullet-dev); bench_peers builds without bullet_dominoes")
endif()
