task: {obstacles: random_static, observation: obstacles}
training: {step_log: false}
