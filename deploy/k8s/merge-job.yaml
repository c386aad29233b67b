# The final merge of a sweep (run after job/toposafe-sweep has completed).
apiVersion: batch/v1
kind: Job
metadata:
  name: toposafe-merge
spec:
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: toposafe:latest
          args: ["merge", "/data/sweep"]
          resources:
            requests: { cpu: "1", memory: "512Mi" }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: toposafe-data
