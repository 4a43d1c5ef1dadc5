# The scenario suite as a Kubernetes Indexed Job: pod i runs `followsim regress --shard i/N`
# (i = JOB_COMPLETION_INDEX), and a second Job waits for every shard's summary.json and runs
# `followsim merge` into one summary.json, report.html and junit.xml.
#
#   kubectl apply -f tools/k8s_regress_job.yaml
#   kubectl wait --for=condition=complete --timeout=3h job/followsim-regress-merge
#   kubectl logs job/followsim-regress-merge          # the merged table
#
# Adapt before use:
#   - image: one holding this checkout at /src, built (/src/build/tools/followsim), with Mesa's
#     EGL for headless rendering (tools/setup.sh installs the Debian packages it needs).
#   - the PersistentVolumeClaim "followsim-runs": ReadWriteMany storage every pod mounts at /runs.
#   - SHARD_COUNT must equal spec.completions (Kubernetes gives a pod its index, not the count).
#   - RUN_ID names the output folder /runs/$RUN_ID; change it (or the Job names) per suite run.
# A shard pod succeeds once it has written its summary.json, whatever its scenarios did, so that
# the Job does not retry failing scenarios; pass/fail is the merge Job's exit status (0 all passed,
# 1 an expectation failed, 2 a run crashed or timed out, or a shard is missing).
apiVersion: batch/v1
kind: Job
metadata:
  name: followsim-regress
  labels: {app: followsim-regress}
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 4            # retries a pod only when regress itself failed to write a summary
  template:
    metadata:
      labels: {app: followsim-regress}
    spec:
      restartPolicy: Never
      containers:
        - name: regress
          image: followsim:latest
          workingDir: /src
          env:
            - {name: SHARD_COUNT, value: "4"}      # = spec.completions
            - {name: RUN_ID, value: "suite-1"}
            - {name: REGRESS_ARGS, value: "-j 2"}  # e.g. "-j 2 --tracker kcf"
          command: ["/bin/bash", "-c"]
          args:
            - |
              set -u
              out="/runs/$RUN_ID/shard-$JOB_COMPLETION_INDEX"
              build/tools/followsim regress scenarios/ --shard "$JOB_COMPLETION_INDEX/$SHARD_COUNT" \
                --out "$out" $REGRESS_ARGS
              rc=$?
              echo "followsim regress exit status $rc"
              test -f "$out/summary.json"
          resources:
            requests: {cpu: "2", memory: 4Gi}
            limits: {memory: 8Gi}
          volumeMounts:
            - {name: runs, mountPath: /runs}
      volumes:
        - name: runs
          persistentVolumeClaim: {claimName: followsim-runs}
---
apiVersion: batch/v1
kind: Job
metadata:
  name: followsim-regress-merge
  labels: {app: followsim-regress}
spec:
  backoffLimit: 0
  template:
    metadata:
      labels: {app: followsim-regress}
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: followsim:latest
          workingDir: /src
          env:
            - {name: SHARD_COUNT, value: "4"}
            - {name: RUN_ID, value: "suite-1"}
            - {name: WAIT_S, value: "10800"}       # give up waiting for shards after this long
          command: ["/bin/bash", "-c"]
          args:
            - |
              set -u
              base="/runs/$RUN_ID"
              waited=0
              # Wait until every shard wrote its summary (or the wait runs out: merge then
              # reports the missing shards and exits 2).
              while :; do
                dirs=()
                for ((i = 0; i < SHARD_COUNT; ++i)); do
                  [[ -f "$base/shard-$i/summary.json" ]] && dirs+=("$base/shard-$i")
                done
                [[ ${#dirs[@]} -eq $SHARD_COUNT || $waited -ge $WAIT_S ]] && break
                sleep 30; waited=$((waited + 30))
              done
              [[ ${#dirs[@]} -gt 0 ]] || { echo "no shard summary under $base"; exit 2; }
              exec build/tools/followsim merge "${dirs[@]}" --out "$base/merged" \
                --junit "$base/merged/junit.xml"
          resources:
            requests: {cpu: "1", memory: 1Gi}
          volumeMounts:
            - {name: runs, mountPath: /runs}
      volumes:
        - name: runs
          persistentVolumeClaim: {claimName: followsim-runs}
