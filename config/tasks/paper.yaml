# The paper's task as an override file (train.launch / evaluate.launch task:=paper, the default): task.yaml as
# it is, the obstacle-free arena and the beta state. config/tasks/<name>.yaml is what task:=<name> loads.
task: {}
