# Example read-only claim for the dataset volume used by synopset.yaml. Bind it to your storage
# (NFS, CephFS, a cluster file system's CSI driver) holding one directory per dataset.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: synopset-datasets
  labels: {app.kubernetes.io/name: synopset}
spec:
  accessModes: [ReadOnlyMany]
  resources:
    requests: {storage: 500Gi}
