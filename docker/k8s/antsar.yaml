# One run on Kubernetes: a Job for the world and the relay behind a headless
# Service (the agents ask it by name: unicast peers, as most clusters have
# no multicast), and an indexed Job whose pods each start one range of
# agents, chosen by the pod's completion index. Image: docker/Dockerfile.
#   kubectl apply -f docker/k8s/antsar.yaml
#   kubectl logs job/antsar-world
apiVersion: v1
kind: Service
metadata:
  name: antsar-world
spec:
  clusterIP: None
  selector:
    app: antsar-world
  ports:
    - name: dds
      protocol: UDP
      port: 7400
---
apiVersion: batch/v1
kind: Job
metadata:
  name: antsar-world
spec:
  backoffLimit: 0
  template:
    metadata:
      labels:
        app: antsar-world
    spec:
      restartPolicy: Never
      containers:
        - name: world
          image: antsar
          args: ["run", "--roles", "world,relay", "--preset", "B8", "--agents", "30", "--walls", "penetrable",
                 "--domain", "7", "--run-id", "1", "--interface", "eth0", "--discovery", "star",
                 "--json", "-", "--quiet"]
---
apiVersion: batch/v1
kind: Job
metadata:
  name: antsar-agents
spec:
  completionMode: Indexed
  completions: 3
  parallelism: 3
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: agents
          image: antsar
          command: ["sh", "-c"]
          # Index k hosts agents 10k .. 10k+9.
          args:
            - >-
              exec antsar run --roles agents=$((JOB_COMPLETION_INDEX * 10))-$((JOB_COMPLETION_INDEX * 10 + 9))
              --preset B8 --agents 30 --walls penetrable --domain 7 --run-id 1 --interface eth0
              --discovery star --peers antsar-world
