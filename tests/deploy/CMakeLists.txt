# Checks of deploy/ (issue 9): shellcheck on the repository's shell scripts, the systemd unit verified
# against the built binary, the Kubernetes manifests parsed and key fields asserted, the Dockerfile's
# stages parsed and their COPY sources and runtime libraries checked, and the Slurm script run for real.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(deploy_check "${CMAKE_CURRENT_SOURCE_DIR}/check_deploy.py")

add_test(NAME deploy.shellcheck COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/shellcheck.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME deploy.systemd_verify
         COMMAND ${Python3_EXECUTABLE} ${deploy_check} systemd "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:synopset>")
add_test(NAME deploy.k8s_manifests COMMAND ${Python3_EXECUTABLE} ${deploy_check} k8s "${PROJECT_SOURCE_DIR}")
add_test(NAME deploy.dockerfile
         COMMAND ${Python3_EXECUTABLE} ${deploy_check} dockerfile "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:synopset>")
add_test(NAME deploy.slurm_job
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh" "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:synopset>"
                 "${SYNOPSET_TRIMMED_RUNS}/duplex20-melt")
set_tests_properties(deploy.slurm_job PROPERTIES TIMEOUT 120)
