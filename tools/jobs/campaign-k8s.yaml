# A Monte Carlo campaign as a Kubernetes indexed Job: pod K runs shard K/20 and writes to a
# shared volume; merge afterwards with
#   ipu campaign merge --out /runs/mc /runs/mc/shard-*
apiVersion: batch/v1
kind: Job
metadata:
  name: ipu-campaign
spec:
  completions: 20
  parallelism: 20
  completionMode: Indexed
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: shard
          image: hera-ipu-tools:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              ipu campaign --scenario monte-carlo --frames 2000 --seed 42 --algorithm threshold-centroid
              --shard "${JOB_COMPLETION_INDEX}/20" --out "/runs/mc/shard-${JOB_COMPLETION_INDEX}"
          env:
            - name: RAYON_NUM_THREADS
              value: "2"
          resources:
            requests: {cpu: "2", memory: "1Gi"}
          volumeMounts:
            - {name: runs, mountPath: /runs}
      volumes:
        - name: runs
          persistentVolumeClaim: {claimName: ipu-campaign-runs}
