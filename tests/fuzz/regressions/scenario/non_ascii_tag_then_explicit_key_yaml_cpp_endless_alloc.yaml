!1e-32				on										2!cc ,anÿ&
?			3!0,auto_max_durcosine_climb'''''''''''''gamma0_deg@h'''''''''''''''''.ÿÏe,}
