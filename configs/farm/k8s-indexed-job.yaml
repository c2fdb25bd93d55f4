# Render one reel job on Kubernetes: an Indexed Job whose pods each render one shard
# (JOB_COMPLETION_INDEX is the 0-based shard index) into a shared ReadWriteMany volume.
#
#   kubectl apply -f configs/farm/k8s-indexed-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/reel-shot
#   # then merge the shard CSVs (any pod with the volume mounted), e.g.
#   kubectl run reel-merge --rm -i --restart=Never --image=registry.example.com/reel:latest \
#     --overrides='<pod spec mounting reel-render at /render>' -- reel stats merge /render/out/shot
#
# Before applying: build and push an image with `reel` on the PATH (and the OpenCL driver of
# your nodes: PoCL for CPU nodes, the vendor ICD for GPU nodes); put the job file and its scene
# files on the volume (paths in the job resolve against the job file's folder); make
# REEL_SHARDS equal to spec.completions.
apiVersion: batch/v1
kind: Job
metadata:
  name: reel-shot
spec:
  completionMode: Indexed      # pods get JOB_COMPLETION_INDEX = 0 .. completions-1
  completions: 16              # the number of shards; REEL_SHARDS below must match
  parallelism: 8               # shards running at once
  backoffLimitPerIndex: 3      # retries per shard (Kubernetes >= 1.29; else use backoffLimit)
  template:
    spec:
      restartPolicy: Never     # required by backoffLimitPerIndex; a retry is a new pod
      # SIGTERM (eviction, node drain, kubectl delete): reel finishes the frame in flight,
      # flushes its CSV and exits; give it longer than one frame takes.
      terminationGracePeriodSeconds: 120
      containers:
        - name: reel
          image: registry.example.com/reel:latest
          env:
            - name: REEL_SHARDS
              value: "16"
          # --resume: a retried pod skips the frames its predecessor finished (frames are
          # renamed into place, so each one on disk is complete). exec: reel receives SIGTERM.
          command: ["/bin/sh", "-c"]
          args:
            - exec reel render /render/jobs/shot.yaml
              --shard "${JOB_COMPLETION_INDEX}/${REEL_SHARDS}" --resume
          resources:
            requests: {cpu: "8", memory: 8Gi}
            limits: {memory: 8Gi}
            # On GPU nodes, e.g.: limits: {nvidia.com/gpu: 1}
          volumeMounts:
            - name: render
              mountPath: /render   # jobs/shot.yaml, its scene, and its output.dir (out/shot)
      volumes:
        - name: render
          persistentVolumeClaim:
            claimName: reel-render   # ReadWriteMany (NFS, CephFS, EFS, Filestore, ...)
