# SynopSet for many users on Kubernetes: Deployment + Service + Ingress (ingress-nginx).
# Every connection of one shared session (the controller and all its viewers) must reach the same
# replica, because the session's playback state and renderer live in that process. The Ingress hashes
# on the `session` query parameter of /ws?dataset=ID&session=NAME (and of page loads carrying it),
# not on a cookie: a viewer opening a shared link in another browser has no cookie.
# Datasets come from a read-only PersistentVolumeClaim `synopset-datasets` (ReadOnlyMany), one
# directory per dataset under /data. Apply: kubectl apply -f deploy/k8s/synopset.yaml
# GPU nodes: uncomment the nodeSelector / nvidia.com/gpu lines (needs the NVIDIA device plugin).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: synopset
  labels: {app.kubernetes.io/name: synopset}
spec:
  replicas: 3
  selector:
    matchLabels: {app.kubernetes.io/name: synopset}
  template:
    metadata:
      labels: {app.kubernetes.io/name: synopset}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      # nodeSelector:
      #   nvidia.com/gpu.present: "true"
      containers:
        - name: synopset
          image: synopset:latest
          imagePullPolicy: IfNotPresent
          # The Ingress host below: the server refuses other Host names (403 bad_host; probes exempt).
          args: ["--allowed-host", "synopset.example.org", "/data"]
          ports:
            - {name: http, containerPort: 8080, protocol: TCP}
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "4", memory: 4Gi}
            #   nvidia.com/gpu: 1
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: datasets, mountPath: /data, readOnly: true}
            - {name: cache, mountPath: /cache}
            - {name: tmp, mountPath: /tmp}
          readinessProbe:
            httpGet: {path: /api/health, port: http}
            initialDelaySeconds: 3
            periodSeconds: 5
            timeoutSeconds: 3
          livenessProbe:
            httpGet: {path: /api/health, port: http}
            initialDelaySeconds: 20
            periodSeconds: 15
            timeoutSeconds: 5
            failureThreshold: 4
      volumes:
        - name: datasets
          persistentVolumeClaim: {claimName: synopset-datasets, readOnly: true}
        - name: cache
          emptyDir: {sizeLimit: 20Gi}
        - name: tmp
          emptyDir: {}
---
apiVersion: v1
kind: Service
metadata:
  name: synopset
  labels: {app.kubernetes.io/name: synopset}
spec:
  selector: {app.kubernetes.io/name: synopset}
  ports:
    - {name: http, port: 80, targetPort: http, protocol: TCP}
---
apiVersion: networking.k8s.io/v1
kind: Ingress
metadata:
  name: synopset
  annotations:
    # Consistent hashing on the session query parameter: one session, one replica.
    nginx.ingress.kubernetes.io/upstream-hash-by: "$arg_session"
    # WebSocket streams are long-lived.
    nginx.ingress.kubernetes.io/proxy-read-timeout: "3600"
    nginx.ingress.kubernetes.io/proxy-send-timeout: "3600"
    nginx.ingress.kubernetes.io/proxy-body-size: "1m"
spec:
  ingressClassName: nginx
  rules:
    - host: synopset.example.org
      http:
        paths:
          - path: /
            pathType: Prefix
            backend:
              service:
                name: synopset
                port: {name: http}
