# Sourced by the tests that need Slurm: start_test_cluster DIR starts a private one-node cluster
# in DIR (scripts/slurm_one_node.sh, docs/slurm.md) and sets SLURM_CONF; where none can start
# here it prints why and exits the test with 77 (skipped); a start that fails otherwise fails
# the test. Needs $source_dir and $work (a directory searchable by all: munged insists).
start_test_cluster() {
  local cluster=$1 output status
  output=$(bash "$source_dir/scripts/slurm_one_node.sh" start "$cluster" 2>"$work/start.err")
  status=$?
  if [ "$status" -eq 77 ]; then
    echo "SKIP: no Slurm cluster can be started here:"
    cat "$work/start.err"
    exit 77
  fi
  if [ "$status" -ne 0 ] || [ "$output" != "export SLURM_CONF=$cluster/slurm.conf" ]; then
    echo "FAIL: the cluster did not start: exit $status, printed '$output'"
    cat "$work/start.err"
    exit 1
  fi
  eval "$output"
}
