# A sweep as a Kubernetes Indexed Job (one pod per shard, index in JOB_COMPLETION_INDEX), followed by
# the merge Job. Both mount the same ReadWriteMany volume claim `toposafe-data` at /data.
#   kubectl apply -f deploy/k8s/sweep-job.yaml
#   kubectl wait --for=condition=complete job/toposafe-sweep --timeout=24h
#   kubectl apply -f deploy/k8s/merge-job.yaml
# Keep SHARD_COUNT equal to `completions`.
apiVersion: batch/v1
kind: Job
metadata:
  name: toposafe-sweep
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: toposafe:latest
          args: ["shard", "/data/sweep", "--runs", "100000", "--threads", "2"]
          env:
            - name: SHARD_COUNT
              value: "16"
          resources:
            requests: { cpu: "2", memory: "512Mi" }
            limits: { cpu: "2", memory: "1Gi" }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: toposafe-data
