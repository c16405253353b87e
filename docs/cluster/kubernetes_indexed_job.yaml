# A Kubernetes Indexed Job: 8 pods, each running one shard of the inputs on a shared volume.
#   kubectl apply -f docs/cluster/kubernetes_indexed_job.yaml
# then, when it has completed:
#   kubectl run seakeep-merge --rm -i --image=seakeep:latest -- seakeep merge-summaries /data/results
# JOB_COMPLETION_INDEX counts from 0; --shard counts from 1.
apiVersion: batch/v1
kind: Job
metadata:
  name: seakeep-study
spec:
  completions: 8
  parallelism: 8
  completionMode: Indexed
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: seakeep
          image: seakeep:latest   # an image with the seakeep binary on its PATH
          command: ["sh", "-c"]
          args:
            - >-
              seakeep run /data/studies --recursive -o /data/results
              --shard $((JOB_COMPLETION_INDEX + 1))/8 --jobs 2 --quiet || [ $? -eq 2 ]
          resources:
            requests: { cpu: "2", memory: "2Gi" }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: seakeep-data }
