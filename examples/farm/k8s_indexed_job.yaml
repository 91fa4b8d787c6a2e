# A Kubernetes Indexed Job: 4 pods, pod i renders shard i of 4. Kubernetes
# sets JOB_COMPLETION_INDEX but not the completion count, so the count is
# given: --shard auto/4 (keep it equal to `completions`). The frames go to a
# shared volume; check them afterwards with
#   canopy check-manifests /frames/manifest_*_of_4.toml --verify
apiVersion: batch/v1
kind: Job
metadata:
  name: canopy-turntable
spec:
  completions: 4
  parallelism: 4
  completionMode: Indexed
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: canopy
          image: registry.example.org/canopy:latest # an image with canopy on PATH
          command: ["canopy", "animate", "/scenes/turntable.toml", "--shard", "auto/4",
                    "-o", "/frames/turntable_%04d.png", "--skip-existing", "--quiet"]
          resources:
            requests: {cpu: "2", memory: "512Mi"}
          volumeMounts:
            - {name: scenes, mountPath: /scenes}
            - {name: frames, mountPath: /frames}
      volumes:
        - name: scenes
          configMap: {name: canopy-scenes} # holds turntable.toml
        - name: frames
          persistentVolumeClaim: {claimName: canopy-frames}
